#pragma once
/// @file A scenario's trial as a tick simulation (docs/design.md): the kernel composes the arm,
/// its collision world, the operator and its control interface, the autonomy policy, the four
/// estimators side by side, the assisting estimator's blending, resolved-rate control and the
/// recorder. Phases, in the kernel's order:
///
///     perception   FK of the arm → end-effector pose
///     operator     operator → raw device signal → interface → (mode, u_h, gripper rate); y_t
///     autonomy     u_r(g) for every goal (potential field, docs/model.md)
///     estimation   every k-th tick: all four estimators step; metric records appended
///     arbitration  α(C) of the assisting estimator, u_blend = (1 − α) u_h + α u_r(g*)
///     controller   resolved-rate control of u_blend → joint velocities within limits
///     integrate    q ← q + q̇ dt unless the motion collides (then a collision event, no motion)
///     record       task completion (gripper closed at the intended goal) ends the trial
///
/// For hardware in the loop (`telos hil`), `SimulationOptions::integrate = false` makes the
/// integrate phase a collision guard: the caller writes the measured arm into the state before
/// each tick and sends the controller's `joint_command` to the robot; a command whose motion
/// over the tick would collide becomes zero (joint velocities; the gripper rate stays) and is
/// recorded as a collision event, as in simulation. `SimState::external_signal`, when set,
/// replaces the simulated operator by a real input device.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/kernel.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/device_signal.hpp"
#include "telos/models/operator/intent_schedule.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_world.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

/// Task metrics of one trial (docs/model.md, "Metrics").
struct TaskMetrics {
  bool completed = false;  ///< the gripper closed within tolerance of the intended goal
  double time_s = 0.0;     ///< first user input to completion (or to the end of the trial)
  std::int64_t mode_switches = 0;
  std::int64_t collisions = 0;  ///< ticks whose motion was rejected because it would collide
  std::int64_t intent_changes = 0;
  std::int64_t ticks = 0;  ///< ticks simulated
};

/// Everything that changes during a trial: one value, copied to snapshot a run.
struct SimState {
  /// A state whose collision world is `world` (the one member without a default).
  explicit SimState(models::CollisionWorld w) : world(std::move(w)) {}

  models::ArmState arm;
  models::CollisionWorld world;    ///< this trial's own collision world (shares the geometry)
  Pose ee_pose;                    ///< end-effector pose at the start of the tick
  Joints q_seen = Joints::Zero();  ///< joints at the start of the tick (what the trace shows)
  double gripper_seen = 0.0;
  models::OperatorState op;
  models::OperatorStatus op_status = models::OperatorStatus::kMoving;
  models::InterfaceState interface;
  models::InterfaceOutput user;  ///< this tick's mode, u_h and gripper rate
  /// When set (by the caller, before a tick), the raw device signal of a real input device: the
  /// operator phase feeds it to the interface instead of stepping the simulated operator, and
  /// the true goal y_t follows the intent schedule drawn at the start (`operator.goal`, if the
  /// scenario gives one). Unset in simulation.
  std::optional<models::DeviceSignal> external_signal;
  std::size_t true_goal = 0;
  std::vector<Twist> autonomy;  ///< u_r(g), one per goal
  models::BankState bank;
  bool inferred = false;  ///< the estimators stepped at least once
  double alpha = 0.0;
  std::size_t assist_goal = 0;
  Twist blended = Twist::Zero();
  models::JointCommand joint_command;
  std::int64_t first_input_tick = -1;
  std::int64_t completed_tick = -1;
  std::int64_t collisions = 0;
  std::int64_t last_collision_tick = -1;
  /// The object of the goal the operator just gave up, while the hand is still inside it: it
  /// stays out of the collision check until the hand is clear of it.
  std::optional<std::size_t> released_object;
  std::string_view collision_a;  ///< the bodies of the last rejected motion (model names)
  std::string_view collision_b;
  /// One metric record per inference step and estimator (capacity reserved for the trial).
  std::array<std::vector<models::StepRecord>, models::kEstimatorCount> records;
};

/// The outcome of one trial.
struct TrialResult {
  std::uint64_t seed = 0;
  std::string status;  ///< "goal-reached", "time-limit" or "failed: <why>"
  std::array<models::EstimatorMetrics, models::kEstimatorCount> estimators;
  TaskMetrics task;
  /// The operator's intent as it happened: the first goal from tick 0, then each change of
  /// intent before the trial ended.
  std::vector<models::IntentSegment> intent;
  /// Every metric as (name, value) in a fixed order: "<estimator>.<metric>", then "task.*".
  [[nodiscard]] std::vector<std::pair<std::string, double>> metric_list() const;
};

/// How a `Simulation` is put together.
struct SimulationOptions {
  /// Integrate the arm (q ← q + q̇ dt with collision checks). False for hardware in the loop,
  /// where the robot moves and the caller writes its measured state into `SimState::arm` (and
  /// the collision world) before each tick; the integrate phase then only guards: a command
  /// whose motion would collide becomes zero and counts in `task.collisions`, with the same
  /// trace columns.
  bool integrate = true;
};

/// A scenario made runnable: the models built once (collision geometry, interface, operator,
/// estimators, controller, references), then any number of trials, from any number of threads.
class Simulation {
 public:
  /// Builds the simulation of `scenario`. Throws `telos::InputError` when a part of the scenario
  /// cannot be built (e.g. a goal without a reference).
  explicit Simulation(Scenario scenario, SimulationOptions options = {});
  /// As above, with `references` as the operator's reference provider instead of making one (and
  /// planning its references again). @pre `references` was made for a scenario with the same
  /// world, goals, start, planner and tick — e.g. `references()` of another simulation of the
  /// same task with other operator, inference or assistance values; plans depend only on their
  /// requests, so every trial is the same as with a provider of its own.
  Simulation(Scenario scenario, SimulationOptions options,
             std::shared_ptr<const models::ReferenceProvider> references);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  [[nodiscard]] const Scenario& scenario() const { return scenario_; }
  [[nodiscard]] const SimulationOptions& options() const { return options_; }
  /// The operator's reference provider (thread-safe, shared by every trial of this simulation),
  /// for `SimulationOptions::references` of another simulation of the same scene.
  [[nodiscard]] std::shared_ptr<const models::ReferenceProvider> references() const;
  [[nodiscard]] const Kernel<SimState>& kernel() const { return *kernel_; }
  /// The context of a trial seeded with `seed`, at tick 0.
  [[nodiscard]] Context<SimState> make_context(std::uint64_t seed) const;
  /// Runs one whole trial; `trace`, if given, receives one row per tick.
  [[nodiscard]] TrialResult run(std::uint64_t seed, TraceSink* trace = nullptr) const;
  /// The trial's result from a finished context.
  [[nodiscard]] TrialResult result(const Context<SimState>& ctx, const KernelStatus& status,
                                   std::uint64_t seed) const;

  struct Parts;  ///< the immutable models the components share; defined in the implementation

 private:
  Scenario scenario_;
  SimulationOptions options_;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<Kernel<SimState>> kernel_;
};

}  // namespace telos::scenarios
