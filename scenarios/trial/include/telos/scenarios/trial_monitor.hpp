#pragma once
/// @file The monitor of a trial's step loop (`Kernel::run`): after every tick it decides whether
/// the trial goes on and, when it ends, records how (`TrialStatus`):
///
///     kernel status after the tick          trial status
///     failed: <why>                         failed: <why>
///     a component asked to end the run      goal-reached when the task was completed at that
///                                           tick, stopped: <component>: <why> otherwise
///     stopped by a predicate or a monitor   stopped: <why>
///     running, tick reached the limit       time-limit
///     running, `stop` returned a status     that status
///
/// The monitor alone decides; the kernel and a pacer (which only decides when a tick runs)
/// never do.

#include <cstdint>
#include <functional>
#include <optional>

#include "telos/core/context.hpp"
#include "telos/core/kernel.hpp"
#include "telos/scenarios/sim_state.hpp"
#include "telos/scenarios/trial_status.hpp"

namespace telos::scenarios {

/// Decides after each tick of a trial whether it goes on (see the file comment).
class TrialMonitor {
 public:
  /// Asked after every running tick: a status ends the trial with that status (e.g. a hardware
  /// fault), nothing lets it go on.
  using Stop = std::function<std::optional<TrialStatus>(const Context<SimState>&)>;

  /// A monitor ending the trial at `end_tick` (exclusive) at the latest, asking `stop` (if set)
  /// after every tick that did not end it otherwise.
  explicit TrialMonitor(std::int64_t end_tick, Stop stop = {})
      : end_tick_(end_tick), stop_(std::move(stop)) {}

  /// The decision after a tick whose kernel status is `status`.
  MonitorDecision operator()(const Context<SimState>& ctx, const KernelStatus& status);

  /// How the trial ended (time-limit until it did).
  [[nodiscard]] const TrialStatus& status() const { return status_; }

  /// The trial status that a finished tick's kernel status means (the first rows of the table).
  [[nodiscard]] static TrialStatus status_of(const SimState& state, const KernelStatus& status);

 private:
  std::int64_t end_tick_;
  Stop stop_;
  TrialStatus status_ = TrialStatus::time_limit();
};

}  // namespace telos::scenarios
