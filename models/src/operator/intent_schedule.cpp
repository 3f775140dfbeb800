#include "telos/models/operator/intent_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "raw_signal_check.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {

[[noreturn]] void fail(std::string_view source, const std::string& message) {
  throw InputError(InputLocation(std::string(source)), message);
}

void check_fraction(double value, std::string_view key, std::string_view source) {
  if (!std::isfinite(value) || value < 0.0 || value > 1.0) {
    fail(source,
         std::string(key) + ": expected a value in [0, 1], got " + detail::format_double(value));
  }
}

}  // namespace

void IntentDrawOptions::validate(std::size_t goal_count, std::string_view source) const {
  if (goal_count == 0) fail(source, "intent: expected at least one goal");
  if (initial_goal && *initial_goal >= goal_count) {
    fail(source, "intent.initial_goal: index " + std::to_string(*initial_goal) +
                     " is not one of the " + std::to_string(goal_count) + " goals");
  }
  check_fraction(change_probability, "intent.change_probability", source);
  check_fraction(change_window_begin, "intent.change_window_begin", source);
  check_fraction(change_window_end, "intent.change_window_end", source);
  if (change_window_end < change_window_begin) {
    fail(source, "intent.change_window_end: expected >= intent.change_window_begin");
  }
  if (!std::isfinite(nominal_duration_s) || nominal_duration_s <= 0.0) {
    fail(source, "intent.nominal_duration_s: expected a finite positive duration, got " +
                     detail::format_double(nominal_duration_s));
  }
}

IntentSchedule IntentSchedule::constant(std::size_t goal) {
  IntentSchedule s;
  s.segments_[0] = {goal, 0};
  s.count_ = 1;
  return s;
}

IntentSchedule IntentSchedule::scripted(std::span<const ScriptedIntent> entries,
                                        std::size_t goal_count, const Clock& clock,
                                        std::string_view source) {
  if (entries.empty() || entries.size() > kMaxSegments) {
    fail(source, "intent.script: expected 1 to " + std::to_string(kMaxSegments) + " entries, got " +
                     std::to_string(entries.size()));
  }
  IntentSchedule s;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const ScriptedIntent& e = entries[i];
    const std::string where = "intent.script[" + std::to_string(i) + "]";
    if (e.goal >= goal_count) {
      fail(source, where + ".goal: index " + std::to_string(e.goal) + " is not one of the " +
                       std::to_string(goal_count) + " goals");
    }
    if (!std::isfinite(e.time_s) || e.time_s < 0.0) {
      fail(source,
           where + ".time_s: expected a finite time >= 0, got " + detail::format_double(e.time_s));
    }
    const std::int64_t tick = clock.ticks(e.time_s);
    if (i == 0 && tick != 0) fail(source, where + ".time_s: the first intent must start at 0");
    if (i > 0) {
      if (tick <= s.segments_[i - 1].start_tick) {
        fail(source, where + ".time_s: expected times increasing by at least one tick");
      }
      if (e.goal == s.segments_[i - 1].goal) {
        fail(source, where + ".goal: the same goal as the entry before (not a change of intent)");
      }
    }
    s.segments_[i] = {e.goal, tick};
  }
  s.count_ = entries.size();
  return s;
}

IntentSchedule IntentSchedule::drawn(const IntentDrawOptions& options, std::size_t goal_count,
                                     const Clock& clock, std::string_view source,
                                     RandomStream& rng) {
  options.validate(goal_count, source);
  const std::size_t first = options.initial_goal ? *options.initial_goal : rng.below(goal_count);
  IntentSchedule s = constant(first);
  if (goal_count < 2 || !rng.bernoulli(options.change_probability)) return s;
  const double t = options.nominal_duration_s *
                   rng.uniform(options.change_window_begin, options.change_window_end);
  // Another goal, uniform over the rest: draw among n − 1 and skip the current one.
  std::size_t next = rng.below(goal_count - 1);
  if (next >= first) ++next;
  // A change at tick 0 would not be a change; it happens at tick 1 at the earliest.
  const std::int64_t tick = std::max<std::int64_t>(1, clock.ticks(t));
  s.segments_[1] = {next, tick};
  s.count_ = 2;
  return s;
}

std::size_t IntentSchedule::goal_at(std::int64_t tick) const {
  TELOS_CHECK(count_ > 0, "goal_at on an empty intent schedule");
  std::size_t g = segments_[0].goal;
  for (std::size_t i = 1; i < count_; ++i) {
    if (tick < segments_[i].start_tick) break;
    g = segments_[i].goal;
  }
  return g;
}

}  // namespace telos::models
