#include "telos/models/operator/device_log_operator.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {

// The first tick that plays a row at `t_s` (DeviceLog::at_tick: k·dt ≥ t_s − 1e-9).
std::int64_t first_tick_at(double t_s, const Clock& clock) {
  constexpr double kTolerance = 1e-9;
  // No trial reaches 2^53 ticks: a row later than that is played at it (and never), which keeps
  // the conversion defined for any finite time.
  constexpr double kLastTick = 9007199254740992.0;
  const double first = std::ceil((t_s - kTolerance) / clock.dt());
  if (!(first < kLastTick)) return static_cast<std::int64_t>(kLastTick);
  auto k = static_cast<std::int64_t>(first);
  while (clock.time(k) + kTolerance < t_s) ++k;
  while (k > 0 && clock.time(k - 1) + kTolerance >= t_s) --k;
  return k;
}

// The labels as a scripted schedule: the first label from time 0, then each change of label
// from the first tick that plays its row (a later row played at the same tick wins).
std::vector<ScriptedIntent> label_intents(const DeviceLog& log, std::span<const Goal> goals,
                                          const Clock& clock) {
  std::vector<ScriptedIntent> intents;
  std::vector<std::int64_t> ticks;
  for (const DeviceLogRow& row : log.rows) {
    const auto goal = find_goal(goals, row.goal);
    if (!goal) {
      std::string names;
      for (const Goal& g : goals) names += (names.empty() ? "" : ", ") + g.name;
      throw InputError(InputLocation(log.source, row.line, row.goal_column),
                       "goal: no goal called '" + row.goal + "'; expected one of: " + names);
    }
    const std::int64_t tick = intents.empty() ? 0 : first_tick_at(row.t_s, clock);
    if (!intents.empty() && intents.back().goal == *goal) continue;
    if (!ticks.empty() && ticks.back() == tick) {
      intents.pop_back();
      ticks.pop_back();
      if (!intents.empty() && intents.back().goal == *goal) continue;
    }
    intents.push_back({*goal, clock.time(tick)});
    ticks.push_back(tick);
  }
  return intents;
}

}  // namespace

DeviceLogOperator::DeviceLogOperator(DeviceLog log, std::span<const Goal> goals, double dt_s,
                                     std::unique_ptr<Operator> schedule)
    : log_(std::move(log)),
      clock_(dt_s),
      goal_count_(goals.size()),
      schedule_(std::move(schedule)) {
  if (log_.rows.empty()) throw InputError(InputLocation(log_.source), "the device log has no rows");
  if (log_.labelled) {
    intents_ = label_intents(log_, goals, clock_);
    (void)IntentSchedule::scripted(intents_, goal_count_, clock_, log_.source);  // checks them
  } else if (!schedule_) {
    throw InputError(InputLocation(log_.source),
                     "a device log without a goal column needs the scenario's intent schedule");
  }
}

OperatorState DeviceLogOperator::initial_state(RandomStream& rng) const {
  if (!log_.labelled) return schedule_->initial_state(rng);
  OperatorState s;
  s.schedule = IntentSchedule::scripted(intents_, goal_count_, clock_, log_.source);
  return s;
}

OperatorOutput DeviceLogOperator::step(const OperatorInput& input,
                                       const ControlInterface& /*interface*/,
                                       const InterfaceState& /*display*/,
                                       const ReferenceProvider& /*references*/,
                                       OperatorState* state, RandomStream& /*rng*/) const {
  OperatorOutput out = begin_scheduled_tick(input, state);
  const DeviceLogTick played = log_.at_tick(input.tick, clock_.dt());
  if (played.ended) {
    out.status = OperatorStatus::kLogEnded;
    return out;
  }
  out.signal = played.signal;
  // Every press among the rows passed since the last tick is one mode switch; a press released
  // again within this tick also shows as the button down for this tick.
  out.signal.button = played.signal.button || played.presses > 0;
  out.signal.presses = played.presses;
  return out;
}

}  // namespace telos::models
