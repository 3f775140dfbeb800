#include "telos/models/operator/command_log_operator.hpp"

#include <algorithm>
#include <utility>

#include "telos/core/input_error.hpp"
#include "telos/models/inference/teleop_log.hpp"

namespace telos::models {

std::vector<LoggedCommand> logged_commands(const TeleopLog& log) {
  require_goal_column(log, "replaying it as an operator");
  std::vector<LoggedCommand> out;
  out.reserve(log.rows.size());
  const double t0 = log.rows.empty() ? 0.0 : log.rows.front().t;
  for (const LogRow& row : log.rows) {
    if (!row.user_twist.tail<3>().isZero(0.0)) {
      throw InputError(InputLocation(log.file, row.line),
                       "wx, wy, wz: expected 0 (the log operator replays translation only)");
    }
    out.push_back({row.t - t0, row.user_twist.head<3>(), *row.goal});
  }
  return out;
}

CommandLogOperator::CommandLogOperator(std::vector<LoggedCommand> commands, std::size_t goal_count,
                                       double dt_s, std::string source)
    : commands_(std::move(commands)),
      goal_count_(goal_count),
      clock_(dt_s),
      source_(std::move(source)) {
  const InputLocation where(source_);
  if (commands_.empty()) throw InputError(where, "operator.log: expected at least one row");
  if (commands_.front().time_s != 0.0)
    throw InputError(where, "operator.log: the first command must be at time 0");
  for (std::size_t i = 0; i < commands_.size(); ++i) {
    if (i > 0 && !(commands_[i].time_s > commands_[i - 1].time_s))
      throw InputError(
          where, "operator.log: row " + std::to_string(i + 1) + ": expected times increasing");
    if (commands_[i].goal >= goal_count_)
      throw InputError(where, "operator.log: row " + std::to_string(i + 1) + ": goal " +
                                  std::to_string(commands_[i].goal) + " out of range");
    if (i == 0 || commands_[i].goal != commands_[i - 1].goal)
      intents_.push_back({commands_[i].goal, commands_[i].time_s});
    start_ticks_.push_back(clock_.ticks(commands_[i].time_s));
  }
  (void)IntentSchedule::scripted(intents_, goal_count_, clock_, source_);  // checks the changes
}

OperatorState CommandLogOperator::initial_state(RandomStream& /*rng*/) const {
  OperatorState s;
  s.schedule = IntentSchedule::scripted(intents_, goal_count_, clock_, source_);
  return s;
}

OperatorOutput CommandLogOperator::step(const OperatorInput& input,
                                        const ControlInterface& interface,
                                        const InterfaceState& display,
                                        const ReferenceProvider& /*references*/,
                                        OperatorState* state, RandomStream& /*rng*/) const {
  OperatorOutput out = begin_scheduled_tick(input, state);
  std::size_t& row = state->model.log_row;
  while (row + 1 < start_ticks_.size() && start_ticks_[row + 1] <= input.tick) ++row;
  if (input.tick > start_ticks_.back()) {
    out.status = OperatorStatus::kLogEnded;
    return out;
  }
  if (interface.active_mode(display) != ControlMode::kTranslation) {
    out.status = OperatorStatus::kSwitchingMode;
    if (!display.button_down) out.signal = interface.switch_signal(1);
    return out;
  }
  SmallVec c(3);
  for (int i = 0; i < 3; ++i) {
    c[i] = std::clamp(commands_[row].velocity[i] / interface.speeds().max_linear, -1.0, 1.0);
  }
  if (!c.isZero(0.0)) out.signal = interface.move_signal(ControlMode::kTranslation, c);
  return out;
}

}  // namespace telos::models
