#pragma once
/// @file The trial side of a hardware-in-the-loop run (`telos hil`): the scenario's simulation
/// with a `MeasuredArmPlant` (the arm as the robot link measured it; the commanded motion guarded
/// against collisions), one kernel tick per paced tick, after an optional slow move to
/// `robot.start`. The transport (robot link, bridge, pacer) stays in telos::hardware: a run steps
/// the trial through the kernel's one loop, `Kernel::run`, with a `hardware::HilSession`'s hooks
/// (`run_hil_trial`); `step` is the same paced tick for a caller stepping by hand.
///
///     prepare(first state)   arm within start_tolerance of robot.start: the trial begins at
///                            once; farther: plan the move (or refuse when moving is off)
///     step(tick):
///       moving:   command the move's joint velocities until it arrives (or times out: fail)
///       trial:    the plant reads the tick's measured state, one kernel tick, the plant's
///                 applied command out (zero joint velocities where the guard saw a collision);
///                 the trial's tick limit or the task's completion finishes the run

#include <cstdint>
#include <functional>
#include <optional>

#include "telos/core/kernel.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/input_device.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/scenarios/measured_arm_plant.hpp"
#include "telos/scenarios/move_to_start.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

/// How a hardware-in-the-loop trial runs.
struct HilTrialOptions {
  std::int64_t trial_ticks = 0;  ///< kernel ticks of the trial proper (its duration / dt)
  /// Move the arm to `robot.start` first when it is farther than `move.start_tolerance_rad`;
  /// false (`--no-move-to-start`): refuse instead.
  bool move_to_start = true;
  MoveToStartOptions move;
};

/// The hooks of `HilTrial::run`.
struct HilTickHooks {
  TraceSink* trace = nullptr;  ///< receives the trial's rows (begun by the caller), if set
  /// Called after every kernel tick, before its command goes out: the tick that ran, the context
  /// after it and the loop's input of that tick.
  std::function<void(std::int64_t, const Context<SimState>&, const hardware::HilTickInput&)>
      after_tick;
};

/// One hardware-in-the-loop trial of a scenario. Not copyable; one per run.
class HilTrial {
 public:
  /// Builds the scenario's simulation (a `MeasuredArmPlant` instead of the integrator) and the
  /// trial's context seeded with `seed`. With `device` (which outlives the trial) the operator is
  /// a `hardware::DeviceOperator` polling it once per kernel tick; without, the scenario's own
  /// (simulated or replayed) operator. Throws `telos::InputError` as `Simulation` does.
  HilTrial(const Scenario& scenario, HilTrialOptions options, std::uint64_t seed,
           hardware::InputDevice* device = nullptr);

  /// Decides, from the first measured state, whether the arm must move to the start first, and
  /// plans that move. Throws `telos::InputError` (naming `robot.start` and the distance) when
  /// the arm is too far and moving is off, or when no collision-free path exists.
  void prepare(const hardware::StatePacket& first);
  /// Paced ticks the whole run may take: the move's budget, then the trial's ticks, then one
  /// to finish.
  [[nodiscard]] std::int64_t max_loop_ticks() const;

  /// One paced tick stepped by hand (see the file comment). `trace`, when not null, receives the
  /// trial's rows (begun by the caller with `simulation().kernel().begin_trace`).
  [[nodiscard]] hardware::HilCommand step(const hardware::HilTickInput& in, TraceSink* trace);

  /// The move to the start through `session`'s paced ticks, if one was planned. True when the
  /// trial may begin (the tick that arrived is held for the trial's first); false when the
  /// session ended (a fault, a signal, the move timed out).
  bool approach(hardware::HilSession& session);
  /// The trial through the simulation kernel's one step loop, `Kernel::run`: the session's
  /// `begin_tick` is the pacing hook (the plant then reads its state), the monitor sends the
  /// plant's applied command and ends the run on a failed tick, the task's completion or the
  /// trial's ticks (with the stop commands). Exceptions propagate (the caller fails the session).
  void run(hardware::HilSession& session, const HilTickHooks& hooks);

  /// True once the move (if any) arrived and the trial's ticks run.
  [[nodiscard]] bool in_trial() const { return trial_start_ >= 0; }
  /// Paced ticks spent moving to the start.
  [[nodiscard]] std::int64_t move_ticks() const { return move_ticks_; }
  /// Kernel ticks the trial ran.
  [[nodiscard]] std::int64_t trial_ticks_run() const { return ctx_.tick(); }
  /// Whether a move was planned (the arm started away from `robot.start`).
  [[nodiscard]] bool moved() const { return move_.has_value(); }
  /// The planned move's duration, s (0 without a move).
  [[nodiscard]] double move_duration_s() const { return move_ ? move_->duration_s() : 0.0; }

  [[nodiscard]] const Simulation& simulation() const { return sim_; }
  [[nodiscard]] const Context<SimState>& context() const { return ctx_; }
  /// The kernel's status after the last tick.
  [[nodiscard]] const KernelStatus& status() const { return status_; }
  /// The trial's result as `telos run` reports it.
  [[nodiscard]] TrialResult result() const { return sim_.result(ctx_, status_, seed_); }

 private:
  hardware::HilCommand trial_step(const hardware::HilTickInput& in, TraceSink* trace);
  // The move's command of a paced tick, or nothing once the arm arrived (the trial begins).
  std::optional<hardware::HilCommand> move_step(const hardware::HilTickInput& in);
  // The command of the tick that just ran, by its status: failed, finished or the applied one.
  [[nodiscard]] hardware::HilCommand command_after_tick() const;

  ArmMeasurement measurement_;  // what the plant reads; before `sim_`, whose plant refers to it
  Simulation sim_;
  HilTrialOptions options_;
  std::uint64_t seed_;
  Context<SimState> ctx_;
  std::optional<MoveToStart> move_;
  std::int64_t move_ticks_ = 0;
  std::int64_t trial_start_ = -1;
  KernelStatus status_{KernelStatus::Kind::kRunning, "", 0};
};

/// What a whole paced run needs besides its trial and bridge (`run_hil_trial`).
struct HilRunRequest {
  hardware::PacerOptions pacer;  ///< the pacer of the handshake and of the loop (dt: the tick)
  hardware::HilRunOptions loop;  ///< stop signal, overrun threshold (`max_ticks` is the trial's)
  TraceSink* trace = nullptr;    ///< receives the trial's rows (begun and ended here), if set
  /// The operator's device, if any: its failure adds the `input-device` fault once.
  const hardware::InputDevice* device = nullptr;
  /// Called once the first state came and the trial decided whether to move to the start.
  std::function<void(const HilTrial&)> prepared;
  /// Called after every kernel tick of the trial (e.g. a live status line): the tick that just
  /// ran, the context after it and the loop's input of that tick.
  std::function<void(std::int64_t, const Context<SimState>&, const hardware::HilTickInput&)>
      after_tick;
};

/// The outcome of `run_hil_trial`.
struct HilRunOutcome {
  hardware::HilResult hil;  ///< the loop's (handshake and move ticks counted apart)
  TrialResult result;       ///< the trial's, with the run's status (`hil_trial_status`)
};

/// A whole hardware-in-the-loop run of `trial` through `bridge`:
///
///     first = await_first_state(pacer, bridge)     // the handshake (zero commands)
///     trial.prepare(first); request.prepared(trial)
///     session = HilSession(pacer, bridge)            // the paced, bridged hooks
///     trial.approach(session)                        // the move to the start, if any
///     trial.run(session)                             // Kernel::run; the plant reads the bridge
///     result = trial.result() with hil_trial_status
///
/// Throws what `prepare` throws (the bridge's destructor then stops the arm).
[[nodiscard]] HilRunOutcome run_hil_trial(HilTrial& trial, hardware::Bridge& bridge,
                                          const HilRunRequest& request);

/// The trial status a run ended with: the kernel's `trial` status when the run completed; else
/// the run's end — `interrupted` for a stop signal, `failed: <why>` for an exception inside a
/// tick or a move that never arrived (unless the kernel failed first), and `failed: hil:
/// <status>` when the link, the driver or the pacer ended it.
[[nodiscard]] TrialStatus hil_trial_status(const hardware::HilResult& run, TrialStatus trial);

}  // namespace telos::scenarios
