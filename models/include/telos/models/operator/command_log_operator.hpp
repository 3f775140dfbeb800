#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "telos/core/clock.hpp"
#include "telos/models/operator/operator.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

struct TeleopLog;

/// One held command of a Cartesian command log: from `time_s` (since the log's first row) on,
/// the linear velocity `velocity` (m/s) toward the true goal `goal`.
struct LoggedCommand {
  double time_s = 0.0;
  Vec3 velocity = Vec3::Zero();
  std::size_t goal = 0;
};

/// An operator that replays a recorded Cartesian command log in the `telos infer` format
/// (`operator.model: log`, docs/operator.md) as joystick commands: a row's command starts at the
/// tick nearest its time (from the first row), round(t / dt), and is held until the next row's;
/// the operator pushes the translation
/// axes to v / `max_linear` (clipped to full deflection; the interface's dead zone compensated).
/// When the joystick is not in translation mode it presses the button until it is. It ignores
/// the plant and the provider, draws nothing, labels each tick with the row's goal, and after
/// the last row's tick returns a neutral signal with status `kLogEnded`.
class CommandLogOperator final : public Operator {
 public:
  /// Throws `telos::InputError` naming `source` when `commands` is empty, does not start at 0,
  /// its times do not increase, a goal is out of range or the goal changes more often than an
  /// intent schedule holds.
  CommandLogOperator(std::vector<LoggedCommand> commands, std::size_t goal_count, double dt_s,
                     std::string source);

  [[nodiscard]] OperatorState initial_state(RandomStream& rng) const override;
  [[nodiscard]] OperatorOutput step(const OperatorInput& input, const ControlInterface& interface,
                                    const InterfaceState& display,
                                    const ReferenceProvider& references, OperatorState* state,
                                    RandomStream& rng) const override;
  [[nodiscard]] std::size_t size() const { return commands_.size(); }

 private:
  std::vector<LoggedCommand> commands_;
  std::vector<ScriptedIntent> intents_;
  std::vector<std::int64_t> start_ticks_;  // round(time_s / dt) of each command
  std::size_t goal_count_ = 0;
  Clock clock_;
  std::string source_;
};

/// The commands of a labelled log read by `read_teleop_log`. Throws `telos::InputError` at the
/// log's line 1 without a `goal` column and at the first row with a non-zero angular command
/// (the replay commands translation only).
[[nodiscard]] std::vector<LoggedCommand> logged_commands(const TeleopLog& log);

}  // namespace telos::models
