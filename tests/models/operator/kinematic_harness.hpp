#pragma once
// A kinematic end effector integrated from the interface's twist: enough plant to close the loop
// around an operator and an interface without the arm model.

#include <cstdint>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/operator/simulated_operator.hpp"
#include "telos/models/operator/task_tolerance.hpp"
#include "telos/models/operator/teleop_step.hpp"

namespace telos::models::testing {

/// A free-flying end-effector pose and a gripper, moved by twists.
struct KinematicArm {
  Pose pose;
  double gripper_closure = 0.0;

  /// p ← p + v dt; R ← exp(w dt) R; closure ← clamp(closure + rate dt, 0, 1).
  void integrate(const InterfaceOutput& u, double dt) {
    pose.position += u.twist.head<3>() * dt;
    const Vec3 w = u.twist.tail<3>() * dt;
    const double angle = w.norm();
    if (angle > 0.0) {
      pose.orientation =
          (Quat(Eigen::AngleAxisd(angle, w / angle)) * pose.orientation).normalized();
    }
    gripper_closure = std::clamp(gripper_closure + u.gripper_rate * dt, 0.0, 1.0);
  }
};

/// What one closed-loop trial did.
struct TrialRecord {
  bool completed = false;          ///< task_complete at the intended goal
  std::int64_t ticks = 0;          ///< ticks run
  std::int64_t mode_switches = 0;  ///< the interface's count
  std::vector<DeviceSignal> signals;
  std::vector<InterfaceOutput> outputs;
  std::vector<std::size_t> labels;
  std::vector<OperatorStatus> statuses;
  Pose final_pose;
  std::size_t final_goal = 0;
};

/// Runs operator + interface + kinematic arm from `start` until the task is complete or
/// `max_ticks` have run.
inline TrialRecord run_trial(const SimulatedOperator& op, const ControlInterface& interface,
                             const ReferenceProvider& references, const Pose& start,
                             std::uint64_t seed, std::int64_t max_ticks, bool keep = true) {
  RandomStream rng = RandomStream::derive(seed, "operator", 0);
  TeleopState state = make_teleop_state(op, interface, rng);
  KinematicArm arm{start, 0.0};
  TrialRecord rec;
  const double dt = op.clock().dt();
  for (std::int64_t tick = 0; tick < max_ticks; ++tick) {
    OperatorInput in;
    in.tick = tick;
    in.ee_pose = arm.pose;
    in.gripper_closure = arm.gripper_closure;
    const TeleopOutput out = teleop_step(op, interface, references, in, &state, rng);
    arm.integrate(out.interface, dt);
    rec.ticks = tick + 1;
    if (keep) {
      rec.signals.push_back(out.op.signal);
      rec.outputs.push_back(out.interface);
      rec.labels.push_back(out.op.intended_goal);
      rec.statuses.push_back(out.op.status);
    }
    rec.final_goal = out.op.intended_goal;
    if (task_complete(arm.pose, op.goals()[out.op.intended_goal].pose, arm.gripper_closure)) {
      rec.completed = true;
      break;
    }
  }
  rec.mode_switches = state.interface.mode_switches;
  rec.final_pose = arm.pose;
  return rec;
}

/// A tabletop scene: the Kinova home end-effector position and three goals 20–30 cm away on the
/// table, each with its own grasp orientation.
inline Pose scene_start() {
  Pose p;
  p.position = Vec3(0.2149, -0.2036, 0.4187);
  p.orientation = Quat::Identity();
  return p;
}

inline std::vector<Goal> scene_goals() {
  auto pose = [](Vec3 position, Vec3 axis, double angle) {
    Pose p;
    p.position = position;
    p.orientation = Quat(Eigen::AngleAxisd(angle, axis.normalized()));
    return p;
  };
  return {{"cup", pose(Vec3(0.40, -0.25, 0.15), Vec3(0, 1, 0), 0.5)},
          {"bowl", pose(Vec3(0.45, 0.0, 0.12), Vec3(1, 0, 0), -0.4)},
          {"can", pose(Vec3(0.30, 0.20, 0.18), Vec3(0, 0, 1), 0.7)}};
}

/// The operator params for "ideal" tests: rational, no tremor, no delay, no magnitude noise.
inline OperatorParams ideal_params() {
  OperatorParams p = OperatorParams::novice();
  p.beta_true = 30.0;
  p.tremor_sd = 0.0;
  p.reaction_delay_s = 0.0;
  p.magnitude_noise_sd = 0.0;
  return p;
}

}  // namespace telos::models::testing
