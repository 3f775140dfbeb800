#include "telos/planners/reference_planner.hpp"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <string_view>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::planners {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using models::ArmState;
using models::JointLimits;
using models::kContinuousJoint;

bool continuous(int i) { return kContinuousJoint[static_cast<std::size_t>(i)]; }

// OMPL's SO(2) lives in [-π, π); telos keeps continuous joints in [0, 2π).
void to_ompl(const Joints& q, ob::State* state) {
  auto* c = state->as<ob::CompoundState>();
  for (int i = 0; i < 6; ++i) {
    const auto ui = static_cast<unsigned int>(i);
    if (continuous(i)) {
      c->as<ob::SO2StateSpace::StateType>(ui)->value = models::wrap_difference(q[i]);
    } else {
      c->as<ob::RealVectorStateSpace::StateType>(ui)->values[0] = q[i];
    }
  }
}

Joints from_ompl(const ob::State* state) {
  const auto* c = state->as<ob::CompoundState>();
  Joints q;
  for (int i = 0; i < 6; ++i) {
    const auto ui = static_cast<unsigned int>(i);
    q[i] = continuous(i) ? models::wrap_angle(c->as<ob::SO2StateSpace::StateType>(ui)->value)
                         : c->as<ob::RealVectorStateSpace::StateType>(ui)->values[0];
  }
  return q;
}

// Hands out one telos stream per sampler a plan allocates, in allocation order (a plan runs on
// one thread, so the order is fixed).
struct SamplerSource {
  RandomStream root;
  std::uint64_t count = 0;
  RandomStream next() { return root.split("sampler " + std::to_string(count++)); }
};

// Samples joint configurations from a telos stream instead of OMPL's generators.
class JointSampler final : public ob::StateSampler {
 public:
  JointSampler(const ob::StateSpace* space, RandomStream stream, const JointLimits& limits)
      : ob::StateSampler(space), stream_(stream), limits_(limits) {}

  void sampleUniform(ob::State* state) override {
    Joints q;
    for (int i = 0; i < 6; ++i) {
      q[i] = continuous(i) ? stream_.uniform(0.0, 2.0 * std::numbers::pi)
                           : stream_.uniform(limits_.lower(i), limits_.upper(i));
    }
    to_ompl(q, state);
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    Joints q = from_ompl(near);
    for (int i = 0; i < 6; ++i) q[i] += stream_.uniform(-distance, distance);
    to_ompl(clamp(q), state);
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    Joints q = from_ompl(mean);
    for (int i = 0; i < 6; ++i) q[i] += stream_.normal(0.0, stddev);
    to_ompl(clamp(q), state);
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

class ArmValidityChecker final : public ob::StateValidityChecker {
 public:
  ArmValidityChecker(const ob::SpaceInformationPtr& si, PlanWorld* world)
      : ob::StateValidityChecker(si), world_(world) {}
  bool isValid(const ob::State* state) const override { return world_->valid(from_ompl(state)); }

 private:
  PlanWorld* world_;
};

// Checks a straight joint-space motion with the collision world's swept-distance sampling, the
// same interpolation the trajectory uses.
class ArmMotionValidator final : public ob::MotionValidator {
 public:
  ArmMotionValidator(const ob::SpaceInformationPtr& si, PlanWorld* world)
      : ob::MotionValidator(si), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const Joints q2 = from_ompl(s2);
    if (!world_->limits.within(q2)) return false;
    const bool ok =
        !world_->world
             .check_motion({from_ompl(s1), world_->gripper}, {q2, world_->gripper}, world_->motion)
             .in_collision;
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const models::MotionCheckResult m = world_->world.check_motion(
        {from_ompl(s1), world_->gripper}, {from_ompl(s2), world_->gripper}, world_->motion);
    if (!m.in_collision) {
      ++valid_;
      return true;
    }
    // The sample before the first colliding one was free: fraction (k−1)/n with k/n = fraction.
    const double free = m.fraction * (m.samples - 1) / m.samples;
    if (last_valid.first != nullptr)
      si_->getStateSpace()->interpolate(s1, s2, free, last_valid.first);
    last_valid.second = free;
    ++invalid_;
    return false;
  }

 private:
  PlanWorld* world_;
};

// OMPL planners and the simplifier each own an `RNG rng_` seeded from OMPL's process-wide seed
// sequence, so their numbers depend on every RNG made before them in the process. Reseeding it
// locally from the plan's seed makes it a function of the request alone.
template <class P>
class Reseeded final : public P {
 public:
  Reseeded(const ob::SpaceInformationPtr& si, std::uint32_t seed) : P(si) {
    this->rng_.setLocalSeed(seed);
  }
};

class ReseededSimplifier final : public og::PathSimplifier {
 public:
  ReseededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed)
      : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si,
                            std::uint32_t seed) {
  if (name == "RRTConnect") return std::make_shared<Reseeded<og::RRTConnect>>(si, seed);
  if (name == "RRT") return std::make_shared<Reseeded<og::RRT>>(si, seed);
  if (name == "RRTstar") return std::make_shared<Reseeded<og::RRTstar>>(si, seed);
  if (name == "BiEST") return std::make_shared<Reseeded<og::BiEST>>(si, seed);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);  // no generator of its own
  return nullptr;
}

std::shared_ptr<ob::CompoundStateSpace> make_space(const JointLimits& limits) {
  auto space = std::make_shared<ob::CompoundStateSpace>();
  for (int i = 0; i < 6; ++i) {
    if (continuous(i)) {
      space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    } else {
      auto r = std::make_shared<ob::RealVectorStateSpace>(1);
      r->setBounds(limits.lower(i), limits.upper(i));
      space->addSubspace(r, 1.0);
    }
  }
  return space;
}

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
  // OMPL logs every plan at info level; keep warnings and errors only (a process-wide setting).
  static std::once_flag quiet;
  std::call_once(quiet, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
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
  auto space = make_space(limits);
  auto source = std::make_shared<SamplerSource>(SamplerSource{root.split("sampling")});
  space->setStateSamplerAllocator([source, limits](const ob::StateSpace* s) {
    return std::make_shared<JointSampler>(s, source->next(), limits);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<ArmValidityChecker>(si, &pw));
  si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, &pw));
  si->setup();

  std::vector<Joints> waypoints;
  bool exact = true;
  if (models::joint_difference(*target, start).cwiseAbs().maxCoeff() < 1e-9) {
    waypoints.push_back(start);
  } else {
    ob::ScopedState<> s(space);
    ob::ScopedState<> g(space);
    to_ompl(start, s.get());
    to_ompl(*target, g.get());
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    // The first solution is enough: optimizing planners would otherwise run to their limit.
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
    pdef->setOptimizationObjective(objective);
    ob::PlannerPtr planner = make_planner(request.planner, si, seed32(root.split("planner")));
    planner->setProblemDefinition(pdef);
    planner->setup();

    std::uint32_t evaluations = 0;
    const std::uint32_t limit = request.max_iterations;
    ob::PlannerTerminationCondition ptc([&evaluations, limit] { return ++evaluations > limit; });
    if (request.time_budget_s > 0.0) {
      ptc = ob::plannerOrTerminationCondition(
          ptc, ob::timedPlannerTerminationCondition(request.time_budget_s));
    }
    const ob::PlannerStatus status = planner->solve(ptc);
    // The solution path owns copies of its states. LazyPRM leaks its roadmap's states unless it
    // is cleared before it is destroyed (seen under LeakSanitizer).
    planner->clear();
    result.iterations = std::min(evaluations, limit);
    if (status != ob::PlannerStatus::EXACT_SOLUTION &&
        status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      result.status = PlanStatus::kNoPath;
      result.message = "planner " + request.planner + " found no path in " +
                       std::to_string(result.iterations) + " iterations";
      return result;
    }
    exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (request.simplify) {
      ReseededSimplifier simplifier(si, seed32(root.split("simplifier")));
      // Shortcuts only: B-spline smoothing adds many states to check for little gain here.
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      simplifier.reduceVertices(path);
    }
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      waypoints.push_back(from_ompl(path.getState(static_cast<unsigned int>(i))));
    }
    // The ends are exactly the start and the approach configuration (not their round trip
    // through OMPL's [-π, π) angles).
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
