#pragma once

#include <memory>
#include <span>
#include <vector>

#include "telos/core/clock.hpp"
#include "telos/models/operator/device_log.hpp"
#include "telos/models/operator/intent_schedule.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// An operator that replays a recorded raw device log (`operator.model: device-log`,
/// docs/operator.md): the signals a real device gave, fed through the scenario's control
/// interface, whichever it is. Tick k plays `DeviceLog::at_tick(k, dt)`: the newest row with
/// t ≤ k·dt, its button held or pressed, and the presses among the rows passed since the
/// previous tick (each one a mode switch, even when released again by this tick, so two presses
/// within one tick switch twice); neutral before the first row; once the log has
/// played out a neutral signal with status `kLogEnded`.
///
/// The true goal y_t: with a `goal` column, the label of the row tick k plays (before the first
/// row, the first row's), as a scripted intent schedule (at most `IntentSchedule::kMaxSegments`
/// segments); without, the intent schedule of the scenario's own operator (`schedule`).
///
/// Tick-pure: the replay position is a function of the tick, so a copied `OperatorState` (a
/// context snapshot) replays the same samples. It ignores the plant and the provider, draws
/// nothing itself and allocates nothing in `step`.
class DeviceLogOperator final : public Operator {
 public:
  /// Replays `log` at ticks of `dt_s`, its labels naming `goals`; `schedule` (needed without
  /// labels, may be null with them) gives the initial state's intent schedule. Throws
  /// `telos::InputError` at the log's `file:line:column` for a label that names no goal, and
  /// naming the log for more changes of goal than a schedule holds or a missing `schedule`.
  DeviceLogOperator(DeviceLog log, std::span<const Goal> goals, double dt_s,
                    std::unique_ptr<Operator> schedule);

  [[nodiscard]] OperatorState initial_state(RandomStream& rng) const override;
  [[nodiscard]] OperatorOutput step(const OperatorInput& input, const ControlInterface& interface,
                                    const InterfaceState& display,
                                    const ReferenceProvider& references, OperatorState* state,
                                    RandomStream& rng) const override;
  /// The log replayed.
  [[nodiscard]] const DeviceLog& log() const { return log_; }

 private:
  DeviceLog log_;
  Clock clock_;
  std::size_t goal_count_ = 0;
  std::vector<ScriptedIntent> intents_;  // from the labels; empty without
  std::unique_ptr<Operator> schedule_;
};

}  // namespace telos::models
