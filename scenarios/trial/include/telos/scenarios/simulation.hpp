#pragma once
/// @file One trial of a scenario as a tick simulation (docs/design.md): the kernel composes the
/// arm (a `Plant`), the operator and its control interface, the autonomy policy, the four
/// estimators side by side, the assisting estimator's blending, resolved-rate control and the
/// task check. Phases, in the kernel's order, each with the slice of `SimState` it owns
/// (sim_state.hpp):
///
///     plant        plant        the plant's arm now (simulated: as integrated; HIL: measured)
///     perception   tick         FK of the sensed arm → end-effector pose
///     operator     teleop       teleop_step: operator → raw device signal → interface →
///                               (mode, u_h, gripper rate); y_t
///     autonomy     tick         u_r(g) for every goal (potential field, docs/model.md)
///     estimation   estimation   every k-th tick: all four estimators step; metric records
///     arbitration  tick         α(C) of the assisting estimator, u_blend = (1 − α) u_h + α u_r(g*)
///     controller   tick         resolved-rate control of u_blend → joint velocities within limits
///     integrate    plant        the plant applies the joint command (simulated: q ← q + q̇ dt
///                               unless the motion collides, `CollisionWorld::check_tick`)
///     task         task         `models::task_complete` at the intended goal ends the trial
///
/// A trial runs in one step loop (`Simulation::run` with `TrialHooks`): `Kernel::run` with a
/// `TrialMonitor`; a before-tick hook may pace it against the wall clock. For hardware in the
/// loop, `SimulationOptions::plant` plugs in another plant (plant.hpp).

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/kernel.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/models/operator/intent_schedule.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/scenarios/plant.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/sim_state.hpp"
#include "telos/scenarios/trial_monitor.hpp"
#include "telos/scenarios/trial_status.hpp"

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

/// The outcome of one trial.
struct TrialResult {
  std::uint64_t seed = 0;
  TrialStatus status;  ///< how the trial ended (trial_status.hpp)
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
  /// Makes the trial's plant once, at assembly (plant.hpp); unset: `make_simulated_plant`, the
  /// integrator with its collision check. Hardware in the loop (`HilTrial`) plugs in a
  /// `MeasuredArmPlant`: the arm as the robot link measured it, the command guarded and left in
  /// `PlantState::applied` for the robot, with the same trace columns.
  PlantFactory plant;
  /// Makes the trial's operator once, at assembly, from the operator the scenario names
  /// (`operator.model`); unset: that operator. Hardware in the loop wraps it in a
  /// `hardware::DeviceOperator`: a person at a real input device, with y_t from the scenario's
  /// intent schedule. The operator phase is the same code for every operator.
  std::function<std::unique_ptr<models::Operator>(std::unique_ptr<models::Operator> scenario)>
      make_operator;
};

/// The hooks of one trial's step loop (`Simulation::run`).
struct TrialHooks {
  /// Receives one row per tick when set.
  TraceSink* trace = nullptr;
  /// Called before every tick (e.g. a pacer waiting for the wall clock); it decides when a tick
  /// runs, never what it does.
  std::function<void(const Context<SimState>&)> before_tick;
  /// Called after every running tick; a status ends the trial with it (`TrialMonitor::Stop`).
  TrialMonitor::Stop stop;
  /// Called after every tick, before the monitor decides (e.g. to capture what a tick revealed).
  std::function<void(const Context<SimState>&)> after_tick;
  /// The tick the trial ends at, at the latest (exclusive); unset: the scenario's time limit.
  std::optional<std::int64_t> end_tick;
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
  /// Runs the trial of `ctx` (made by `make_context(seed)`) in the step loop with `hooks` until
  /// its monitor ends it; the trace, if any, is begun and ended here.
  [[nodiscard]] TrialResult run(Context<SimState>& ctx, std::uint64_t seed,
                                const TrialHooks& hooks) const;
  /// The trial's result from a finished context that ended with `status`.
  [[nodiscard]] TrialResult result(const Context<SimState>& ctx, TrialStatus status,
                                   std::uint64_t seed) const;
  /// As above, for a loop run outside `run`: the status is `TrialMonitor::status_of(status)`.
  [[nodiscard]] TrialResult result(const Context<SimState>& ctx, const KernelStatus& status,
                                   std::uint64_t seed) const;

  struct Parts;  ///< the immutable models the components share; defined in the implementation

 private:
  Scenario scenario_;
  SimulationOptions options_;
  std::unique_ptr<Parts> parts_;
  std::unique_ptr<const Plant> plant_;
  std::unique_ptr<Kernel<SimState>> kernel_;
};

}  // namespace telos::scenarios
