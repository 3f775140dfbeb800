#include "telos/scenarios/move_to_start.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "telos/core/input_error.hpp"
#include "telos/models/robot/mico_kinematics.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/planners/reference_planner.hpp"

namespace telos::scenarios {

double distance_to_start(const Scenario& scenario, const Joints& q) {
  return models::joint_difference(scenario.start, models::wrap_joints(q)).cwiseAbs().maxCoeff();
}

MoveToStart::MoveToStart(std::shared_ptr<const planners::ReferenceTrajectory> path, Joints start,
                         MoveToStartOptions options)
    : path_(std::move(path)), start_(std::move(start)), options_(options) {}

MoveToStart MoveToStart::plan(const Scenario& scenario, const models::ArmState& measured,
                              const MoveToStartOptions& options) {
  const InputLocation where(scenario.source.empty() ? "robot.start" : scenario.source);
  const models::JointLimits limits;
  if (!measured.q.allFinite() || !limits.within(measured.q)) {
    throw InputError(where,
                     "robot.start: the arm's measured joints are outside their limits; "
                     "move it by hand into range first");
  }
  planners::PlanRequest request;
  request.start = {models::wrap_joints(measured.q), std::clamp(measured.gripper, 0.0, 1.0)};
  request.goal = models::MicoKinematics().end_effector_pose(scenario.start);
  request.goal_configuration = scenario.start;
  request.approach_distance_m = 0.0;
  request.planner = scenario.planner.name == "straight-line" ? "RRTConnect" : scenario.planner.name;
  request.max_iterations = static_cast<std::uint32_t>(scenario.planner.max_iterations);
  request.seed = scenario.planner.seed;
  request.timing.dt_s = scenario.trial.dt_s;
  request.timing.velocity_scale = options.speed_fraction;
  request.timing.max_linear_speed = options.max_linear_speed;
  const planners::ReferencePlanner planner(models::CollisionModel::make(scenario.scene));
  const planners::PlanResult result = planner.plan(request);
  if (!result.trajectory || result.status != planners::PlanStatus::kExact) {
    throw InputError(where,
                     "robot.start: no collision-free path from the arm's pose to the "
                     "start: " +
                         result.message);
  }
  return MoveToStart(result.trajectory, models::wrap_joints(scenario.start), options);
}

Joints MoveToStart::command(std::int64_t tick, const Joints& q) const {
  const double dt = path_->dt();
  const Joints& here = path_->at_tick(tick).q;
  const Joints& next = path_->at_tick(tick + 1).q;
  Joints qd = models::joint_difference(next, here) / dt +
              options_.gain_per_s * models::joint_difference(here, models::wrap_joints(q));
  double worst = 1.0;
  for (int j = 0; j < 6; ++j) {
    worst = std::max(worst, std::abs(qd[j]) / (options_.speed_fraction * limits_.max_speed[j]));
  }
  return qd / worst;
}

bool MoveToStart::arrived(std::int64_t tick, const Joints& q) const {
  const auto path_ticks = static_cast<std::int64_t>(path_->samples().size()) - 1;
  return tick >= path_ticks &&
         models::joint_difference(start_, models::wrap_joints(q)).cwiseAbs().maxCoeff() <=
             options_.arrival_tolerance_rad;
}

bool MoveToStart::timed_out(std::int64_t tick) const {
  return static_cast<double>(tick) * path_->dt() > path_->duration() + options_.settle_s;
}

}  // namespace telos::scenarios
