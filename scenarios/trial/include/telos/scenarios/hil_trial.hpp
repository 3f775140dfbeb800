#pragma once
/// @file The trial side of a hardware-in-the-loop run (`telos hil`): the scenario's simulation
/// with its integrate phase as a collision guard, stepped once per paced tick on the arm's
/// measured state, after an optional slow move to `robot.start`. The transport (robot link,
/// bridge, pacer) stays in telos::hardware; `step` is the `HilStep` of `hardware::run_hil`.
///
///     prepare(first state)   arm within start_tolerance of robot.start: the trial begins at
///                            once; farther: plan the move (or refuse when moving is off)
///     step(tick):
///       moving:   command the move's joint velocities until it arrives (or times out: fail)
///       trial:    measured joints and gripper → SimState::arm, one kernel tick, joint command
///                 out (zero where the guard saw a collision); the trial's tick limit or the
///                 task's completion finishes the run

#include <cstdint>
#include <optional>

#include "telos/core/kernel.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/models/operator/device_signal.hpp"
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

/// One hardware-in-the-loop trial of a scenario. Not copyable; one per run.
class HilTrial {
 public:
  /// Builds the scenario's simulation (collision guard instead of integration) and the trial's
  /// context seeded with `seed`. Throws `telos::InputError` as `Simulation` does.
  HilTrial(const Scenario& scenario, HilTrialOptions options, std::uint64_t seed);

  /// Decides, from the first measured state, whether the arm must move to the start first, and
  /// plans that move. Throws `telos::InputError` (naming `robot.start` and the distance) when
  /// the arm is too far and moving is off, or when no collision-free path exists.
  void prepare(const hardware::StatePacket& first);
  /// Paced ticks the whole run may take: the move's budget, then the trial's ticks, then one
  /// to finish.
  [[nodiscard]] std::int64_t max_loop_ticks() const;

  /// One paced tick (see the file comment). `signal`, when not null, is a real input device's
  /// raw signal for this tick; `trace`, when not null, receives the trial's rows (begun by the
  /// caller with `simulation().kernel().begin_trace`).
  [[nodiscard]] hardware::HilCommand step(const hardware::HilTickInput& in,
                                          const models::DeviceSignal* signal, TraceSink* trace);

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
  hardware::HilCommand trial_step(const hardware::HilTickInput& in,
                                  const models::DeviceSignal* signal, TraceSink* trace);

  Simulation sim_;
  HilTrialOptions options_;
  std::uint64_t seed_;
  Context<SimState> ctx_;
  std::optional<MoveToStart> move_;
  std::int64_t move_ticks_ = 0;
  std::int64_t trial_start_ = -1;
  KernelStatus status_{KernelStatus::Kind::kRunning, "", 0};
};

}  // namespace telos::scenarios
