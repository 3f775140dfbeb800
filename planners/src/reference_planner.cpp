#include "telos/planners/reference_planner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string_view>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/world/collision_module.hpp"
#include "telos/planners/joint_space_search.hpp"
#include "telos/planners/planner_module.hpp"

namespace telos::planners {

namespace {

using models::ArmState;
using models::JointLimits;
using models::kContinuousJoint;

bool continuous(int i) { return kContinuousJoint[static_cast<std::size_t>(i)]; }

// The search's coordinates keep continuous joints in [-π, π) (OMPL's SO(2)); telos keeps them in
// [0, 2π).
Joints to_search(const Joints& q) {
  Joints out = q;
  for (int i = 0; i < 6; ++i) {
    if (continuous(i)) out[i] = models::wrap_difference(q[i]);
  }
  return out;
}

Joints from_search(const Joints& q) {
  Joints out = q;
  for (int i = 0; i < 6; ++i) {
    if (continuous(i)) out[i] = models::wrap_angle(q[i]);
  }
  return out;
}

// Samples joint configurations from a telos stream (the search's own generators are not used).
class JointSampler final : public JointSearchSampler {
 public:
  JointSampler(RandomStream stream, const JointLimits& limits) : stream_(stream), limits_(limits) {}

  Joints uniform() override {
    Joints q;
    for (int i = 0; i < 6; ++i) {
      q[i] = continuous(i) ? stream_.uniform(0.0, 2.0 * std::numbers::pi)
                           : stream_.uniform(limits_.lower(i), limits_.upper(i));
    }
    return to_search(q);
  }

  Joints uniform_near(const Joints& near, double distance) override {
    Joints q = from_search(near);
    for (int i = 0; i < 6; ++i) q[i] += stream_.uniform(-distance, distance);
    return to_search(clamp(q));
  }

  Joints gaussian(const Joints& mean, double stddev) override {
    Joints q = from_search(mean);
    for (int i = 0; i < 6; ++i) q[i] += stream_.normal(0.0, stddev);
    return to_search(clamp(q));
  }

 private:
  Joints clamp(Joints q) const {
    q[1] = std::clamp(q[1], limits_.j2_min, limits_.j2_max);
    q[2] = std::clamp(q[2], limits_.j3_min, limits_.j3_max);
    return models::wrap_joints(q);
  }

  RandomStream stream_;
  JointLimits limits_;
};

// The plan's own collision world and what the checks ask of it.
struct PlanWorld {
  models::CollisionWorld world;
  double gripper = 0.0;
  models::CollisionRequest request;
  models::MotionCheckOptions motion;
  JointLimits limits;

  bool valid(const Joints& q) {
    return limits.within(q) && !world.collide(ArmState{q, gripper}, request).in_collision;
  }
};

// The scene as the joint-space search sees it: states and straight motions checked with the
// collision world's swept-distance sampling (the same interpolation the trajectory uses), and
// one telos stream per sampler, handed out in allocation order (a plan runs on one thread).
class SearchWorld final : public JointSearchWorld {
 public:
  SearchWorld(PlanWorld* world, RandomStream sampling) : world_(world), sampling_(sampling) {}

  bool valid(const Joints& q) override { return world_->valid(from_search(q)); }

  bool motion_free(const Joints& from, const Joints& to) override {
    const Joints q2 = from_search(to);
    if (!world_->limits.within(q2)) return false;
    return !world_->world
                .check_motion({from_search(from), world_->gripper}, {q2, world_->gripper},
                              world_->motion)
                .in_collision;
  }

  JointMotionCheck check_motion(const Joints& from, const Joints& to) override {
    const models::MotionCheckResult m = world_->world.check_motion(
        {from_search(from), world_->gripper}, {from_search(to), world_->gripper}, world_->motion);
    if (!m.in_collision) return {};
    // The sample before the first colliding one was free: fraction (k−1)/n with k/n = fraction.
    return {false, m.fraction * (m.samples - 1) / m.samples};
  }

  std::unique_ptr<JointSearchSampler> make_sampler() override {
    return std::make_unique<JointSampler>(sampling_.split("sampler " + std::to_string(count_++)),
                                          world_->limits);
  }

 private:
  PlanWorld* world_;
  RandomStream sampling_;
  std::uint64_t count_ = 0;
};

std::uint32_t seed32(RandomStream stream) {
  return static_cast<std::uint32_t>(stream.next_u64() >> 32U);
}

void validate(const PlanRequest& r, const models::CollisionModel& model) {
  const InputLocation where("plan request");
  const JointLimits limits;
  if (!r.start.q.allFinite() || !limits.within(r.start.q) || !std::isfinite(r.start.gripper) ||
      r.start.gripper < 0.0 || r.start.gripper > 1.0) {
    std::ostringstream os;
    os << "start: expected finite joints within the j2/j3 limits and a gripper in [0, 1], got ["
       << r.start.q.transpose() << "] gripper " << r.start.gripper;
    throw InputError(where, os.str());
  }
  if (!r.goal.position.allFinite() || !r.goal.orientation.coeffs().allFinite() ||
      std::abs(r.goal.orientation.norm() - 1.0) > 1e-6) {
    throw InputError(where, "goal: expected a finite position and a unit quaternion");
  }
  if (r.goal_configuration &&
      (!r.goal_configuration->allFinite() || !limits.within(*r.goal_configuration))) {
    throw InputError(where, "goal_configuration: expected finite joints within the j2/j3 limits");
  }
  if (r.goal_object && *r.goal_object >= model.scene().objects().size()) {
    throw InputError(where, "goal_object: index " + std::to_string(*r.goal_object) +
                                " is not an object of the scene");
  }
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!std::isfinite(r.approach_distance_m) || r.approach_distance_m < 0.0 ||
      !positive(r.approach_step_m) || !positive(r.motion_resolution_m) ||
      !std::isfinite(r.time_budget_s) || r.time_budget_s < 0.0 || r.max_iterations == 0) {
    throw InputError(where,
                     "expected approach distance >= 0, positive approach step, motion "
                     "resolution and iterations, and a time budget >= 0");
  }
  if (!positive(r.timing.dt_s) || !positive(r.timing.max_linear_speed) ||
      !(r.timing.velocity_scale > 0.0 && r.timing.velocity_scale <= 1.0)) {
    throw InputError(where, "timing: expected positive dt and speed, velocity scale in (0, 1]");
  }
  if (r.ik.random_seeds < 0 || r.ik.max_iterations < 1 || !positive(r.ik.position_tolerance_m) ||
      !positive(r.ik.orientation_tolerance_rad)) {
    throw InputError(where, "ik: expected seeds >= 0, iterations >= 1, positive tolerances");
  }
}

// The straight Cartesian approach from the approach configuration to the goal pose, as joint
// waypoints (excluding `from`), or nothing when IK loses track or a step collides.
std::optional<std::vector<Joints>> straight_approach(const InverseKinematics& ik,
                                                     const Joints& from, const Pose& approach,
                                                     const Pose& goal, double step_m,
                                                     PlanWorld* world,
                                                     const models::MotionCheckOptions& motion) {
  const Vec3 line = goal.position - approach.position;
  const int steps = std::max(1, static_cast<int>(std::ceil(line.norm() / step_m)));
  std::vector<Joints> out;
  Joints q = from;
  for (int k = 1; k <= steps; ++k) {
    Pose target = goal;
    target.position = approach.position + (static_cast<double>(k) / steps) * line;
    const std::optional<IkSolution> s = ik.refine(target, q);
    if (!s) return std::nullopt;
    // A step of a few millimetres needs a small joint change; a big one is a branch switch.
    if (models::joint_difference(s->q, q).cwiseAbs().maxCoeff() > 0.2) return std::nullopt;
    if (world->world.check_motion({q, world->gripper}, {s->q, world->gripper}, motion)
            .in_collision) {
      return std::nullopt;
    }
    q = s->q;
    out.push_back(q);
  }
  return out;
}

PlanResult make_result(PlanStatus status, std::string message) {
  PlanResult r;
  r.status = status;
  r.message = std::move(message);
  return r;
}

}  // namespace

ReferencePlanner::ReferencePlanner(std::shared_ptr<const models::CollisionModel> model)
    : model_(std::move(model)) {
  TELOS_CHECK(model_ != nullptr, "planner needs a collision model");
}

PlanResult ReferencePlanner::plan(const PlanRequest& request) const {
  validate(request, *model_);
  constexpr std::array<std::string_view, 5> kPlanners = {"RRTConnect", "RRT", "RRTstar", "BiEST",
                                                         "LazyPRM"};
  if (std::find(kPlanners.begin(), kPlanners.end(), request.planner) == kPlanners.end()) {
    throw InputError(InputLocation("plan request"),
                     "planner: unknown planner '" + request.planner +
                         "' (expected RRTConnect, RRT, RRTstar, BiEST or LazyPRM)");
  }
  const RandomStream root(request.seed);
  const JointLimits limits = request.timing.limits;
  const Joints start = models::wrap_joints(request.start.q);

  PlanWorld pw{models::CollisionWorld(model_), request.start.gripper, {}, {}, limits};
  pw.motion.resolution_m = request.motion_resolution_m;
  pw.motion.request = pw.request;
  // A planner's motions are unrelated to each other: no distance bound carries over.
  pw.motion.method = models::MotionCheckMethod::kExhaustive;

  if (const auto hit = pw.world.collide(ArmState{start, pw.gripper}, pw.request);
      hit.in_collision) {
    return make_result(PlanStatus::kStartInCollision,
                       "start collides: " + std::string(hit.pair.name_a) + " with " +
                           std::string(hit.pair.name_b));
  }

  // The approach pose: backed off along the grasp axis (z of the goal frame).
  Pose approach = request.goal;
  approach.position -= request.approach_distance_m * request.goal.rotation().col(2);
  const bool has_approach = request.approach_distance_m > 0.0;
  models::CollisionRequest touching = pw.request;  // the goal object may be touched at the goal
  touching.ignore_object = request.goal_object;
  models::MotionCheckOptions approach_motion = pw.motion;
  approach_motion.request = touching;

  PlanResult result;
  std::optional<Joints> target;
  std::vector<Joints> approach_path;
  if (request.goal_configuration) {
    target = models::wrap_joints(*request.goal_configuration);
    if (const auto hit = pw.world.collide(ArmState{*target, pw.gripper}, pw.request);
        hit.in_collision) {
      return make_result(PlanStatus::kNoPath,
                         "the goal configuration collides: " + std::string(hit.pair.name_a) +
                             " with " + std::string(hit.pair.name_b));
    }
  }
  const InverseKinematics ik(request.ik);
  RandomStream ik_stream = root.split("ik");
  const IkResult solutions = target ? IkResult{}
                                    : ik.solve(approach, start, ik_stream, &pw.world,
                                               has_approach ? pw.request : touching, pw.gripper);
  result.ik_solutions = static_cast<int>(solutions.solutions.size());
  if (!target && !solutions.found()) {
    result.status = PlanStatus::kNoIkSolution;
    result.message = "no collision-free configuration reaches the approach pose (" +
                     std::to_string(solutions.converged) + " of " +
                     std::to_string(solutions.seeds_tried) + " seeds converged, " +
                     std::to_string(solutions.in_collision) + " in collision)";
    return result;
  }

  // The nearest approach configuration whose straight approach is free.
  for (const IkSolution& s : solutions.solutions) {
    if (target) break;
    if (!has_approach) {
      target = s.q;
      break;
    }
    auto path = straight_approach(ik, s.q, approach, request.goal, request.approach_step_m, &pw,
                                  approach_motion);
    if (path) {
      target = s.q;
      approach_path = std::move(*path);
      break;
    }
  }
  if (!target) {
    result.status = PlanStatus::kNoPath;
    result.message = "every straight approach to the goal is blocked";
    return result;
  }
  result.approach_configuration = target;

  // Joint-space plan from the start to the approach configuration.
  std::vector<Joints> waypoints;
  bool exact = true;
  if (models::joint_difference(*target, start).cwiseAbs().maxCoeff() < 1e-9) {
    waypoints.push_back(start);
  } else {
    JointSearchProblem problem;
    problem.start = to_search(start);
    problem.goal = to_search(*target);
    for (int i = 0; i < 6; ++i) {
      problem.lower[static_cast<std::size_t>(i)] = limits.lower(i);
      problem.upper[static_cast<std::size_t>(i)] = limits.upper(i);
    }
    problem.planner = request.planner;
    problem.max_iterations = request.max_iterations;
    problem.time_budget_s = request.time_budget_s;
    problem.simplify = request.simplify;
    problem.planner_seed = seed32(root.split("planner"));
    problem.simplifier_seed = seed32(root.split("simplifier"));
    SearchWorld world(&pw, root.split("sampling"));
    // The search asks exact collision questions from inside OMPL, which an exception must not
    // cross (OMPL would leak the states it holds): a missing collision module is reported here.
    (void)models::CollisionModule::narrowphase();
    // The first plan of the process loads the planner module (OMPL); cached plans never do.
    const JointSearchResult found = PlannerModule::search().search(problem, &world);
    result.iterations = found.iterations;
    if (found.outcome == JointSearchOutcome::kNoPath || found.path.empty()) {
      result.status = PlanStatus::kNoPath;
      result.message = "planner " + request.planner + " found no path in " +
                       std::to_string(result.iterations) + " iterations";
      return result;
    }
    exact = found.outcome == JointSearchOutcome::kExact;
    waypoints.reserve(found.path.size());
    for (const Joints& q : found.path) waypoints.push_back(from_search(q));
    // The ends are exactly the start and the approach configuration (not their round trip
    // through the search's [-π, π) angles).
    waypoints.front() = start;
    if (exact) waypoints.back() = *target;
  }

  const std::size_t approach_start = waypoints.size() - 1;
  if (exact) waypoints.insert(waypoints.end(), approach_path.begin(), approach_path.end());
  result.trajectory = std::make_shared<const ReferenceTrajectory>(std::move(waypoints),
                                                                  request.timing, approach_start);
  result.status = exact ? PlanStatus::kExact : PlanStatus::kApproximate;
  result.message = exact ? "exact" : "approximate: the planner ended short of the approach pose";
  return result;
}

}  // namespace telos::planners
