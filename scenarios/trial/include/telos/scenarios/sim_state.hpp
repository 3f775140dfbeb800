#pragma once
/// @file The state of one trial, one slice per owner. The kernel's contract is in place and
/// phase-ordered (component.hpp): every component is handed the one `SimState`, writes only the
/// slice it owns and reads the slices earlier phases wrote. Who owns what:
///
///     slice        written by                      read by
///     plant        plant (sense), integrate         perception, operator, controller, task
///     teleop       operator                         estimation, arbitration, integrate, result
///     estimation   estimation                       arbitration, result, the study's capture
///     tick         one phase each (see TickOutputs) later phases of the same tick, the trace
///     task         task                             result
///
/// `SimState` is a value: copying a context snapshots a trial, and stepping the copy replays it.

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/models/operator/teleop_step.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::scenarios {

/// The plant's slice: the arm and what moving it involves. `arm` is the arm now: the plant phase
/// (first of the tick) brings it up to date — a hardware plant writes the measured arm; the
/// simulated plant's arm is what its integrate phase wrote at the end of the previous tick.
struct PlantState {
  /// A plant slice whose collision world is `w` (the one member without a default).
  explicit PlantState(models::CollisionWorld w) : world(std::move(w)) {}

  models::ArmState arm;
  /// A derived output of the plant, computed once per configuration: the link frames of `arm.q`
  /// (`models::MicoKinematics::link_frames`), written by whoever writes `arm` (the plant phase of
  /// a measured arm, the integrate phase when the simulated arm moves, the trial's set-up).
  /// Perception (the end-effector pose), the controller (the Jacobian) and the task phase read
  /// them instead of running the forward kinematics again; from the plant phase to the integrate
  /// phase they are also the frames of `sensed`. The identity until the first write.
  models::LinkFrames arm_frames = identity_frames();
  /// The arm as the plant phase read it at the start of this tick (what the trace shows, and
  /// what perception looks at); `arm` may move on during the tick.
  models::ArmState sensed;
  /// A cache: this trial's collision world (sharing the model's geometry), its arm bodies kept
  /// at `arm` by whoever writes `arm`.
  models::CollisionWorld world;
  /// The operator's goal at the last actuation: when y_t moves on, the old goal's object is
  /// released.
  std::size_t goal = 0;
  /// The object of the goal the operator just gave up, while the hand is still inside it: it
  /// stays out of the collision check until the hand is clear of it.
  std::optional<std::size_t> released_object;
  /// The command the integrate phase applied this tick: the controller's joint command, with
  /// zero joint velocities when its motion was rejected as colliding (what a real arm is sent).
  models::JointCommand applied;
  std::int64_t collisions = 0;  ///< ticks whose motion was rejected as colliding
  /// The last rejected motion (`models::CollisionWorld::check_tick`), with its tick.
  std::optional<models::CollisionEvent> last_collision;

  /// Sets `arm` to `state` and `arm_frames` to its link frames under `kinematics`.
  void set_arm(const models::ArmState& state, const models::MicoKinematics& kinematics) {
    arm = state;
    kinematics.link_frames(arm.q, &arm_frames);
  }

 private:
  static models::LinkFrames identity_frames() {
    models::LinkFrames f;
    for (auto& frame : f) frame.setIdentity();
    return f;
  }
};

/// The operator phase's slice: the operator and its control interface, and what they reveal.
struct TeleopSlice {
  models::TeleopState state;  ///< the operator's and the interface's own state (teleop_step)
  models::OperatorStatus status = models::OperatorStatus::kMoving;
  std::size_t true_goal = 0;           ///< y_t, the goal the operator wants at this tick
  models::DeviceSignal signal;         ///< the raw device signal the interface read this tick
  std::int64_t first_input_tick = -1;  ///< the first tick with a user command (-1: none yet)
};

/// The estimation phase's slice: the four estimators and their metric records.
struct EstimationState {
  models::BankState bank;
  bool inferred = false;  ///< the estimators stepped at least once
  /// One metric record per inference step and estimator (capacity reserved for the trial).
  std::array<std::vector<models::StepRecord>, models::kEstimatorCount> records;
};

/// Per-tick outputs: each written by one phase and read by later phases of the same tick (and by
/// the trace); the next tick overwrites them, except `autonomy`, which autonomy keeps (with the
/// pose it was computed at, `autonomy_pose`) while the end-effector pose keeps its bits.
struct TickOutputs {
  Pose ee_pose;                  ///< perception: the end-effector pose of `PlantState::sensed`
  models::InterfaceOutput user;  ///< operator: this tick's mode, u_h and gripper rate
  std::vector<Twist> autonomy;   ///< autonomy: u_r(g), one per goal (sized once)
  /// autonomy: the end-effector pose `autonomy` was computed at. The field depends on nothing
  /// else that changes during a trial, so a tick whose pose has the same bits keeps `autonomy`.
  std::optional<Pose> autonomy_pose;
  double alpha = 0.0;                  ///< arbitration: the blending weight
  std::size_t assist_goal = 0;         ///< arbitration: the goal assistance pulls toward
  Twist blended = Twist::Zero();       ///< arbitration: u_blend
  models::JointCommand joint_command;  ///< controller: what the plant is told to do
};

/// The task phase's slice: whether and when the task was completed.
struct TaskState {
  std::int64_t completed_tick = -1;  ///< the tick at whose end `task_complete` held (-1: never)
};

/// Everything that changes during a trial, by owner (see the file comment).
struct SimState {
  /// A state whose plant's collision world is `world`.
  explicit SimState(models::CollisionWorld world) : plant(std::move(world)) {}

  PlantState plant;
  TeleopSlice teleop;
  EstimationState estimation;
  TickOutputs tick;
  TaskState task;
};

}  // namespace telos::scenarios
