#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "telos/core/clock.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::models {

/// One scripted intent: from `time_s` on, the operator wants goal number `goal`.
struct ScriptedIntent {
  std::size_t goal = 0;
  double time_s = 0.0;
};

/// How a drawn intent schedule is made: an initial goal (given, or uniform over the goals) and,
/// with probability `change_probability`, one change of intent at a time uniform in
/// [`change_window_begin`, `change_window_end`] × `nominal_duration_s`, to another goal drawn
/// uniformly among the rest.
struct IntentDrawOptions {
  std::optional<std::size_t> initial_goal;  ///< nothing: drawn uniformly
  double change_probability = 0.0;          ///< `intent.change_probability`, in [0, 1]
  double nominal_duration_s = 30.0;         ///< `intent.nominal_duration_s`, the trial's length
  double change_window_begin = 0.2;         ///< `intent.change_window_begin`, fraction in [0, 1]
  double change_window_end = 0.6;           ///< `intent.change_window_end`, fraction in [begin, 1]

  /// Throws `telos::InputError` naming `source` and the key unless the values are in range and
  /// `initial_goal < goal_count`.
  void validate(std::size_t goal_count, std::string_view source) const;
};

/// A segment of an intent schedule: goal `goal` from tick `start_tick` on.
struct IntentSegment {
  std::size_t goal = 0;
  std::int64_t start_tick = 0;
};

/// The goal the operator wants at every tick: a short, fixed-capacity list of segments (a value
/// that copies without the heap). Its labels are the true goals metrics score against. A change
/// at time t_s takes effect at tick `round(t_s / dt)`.
class IntentSchedule {
 public:
  static constexpr std::size_t kMaxSegments = 8;

  /// A schedule that wants `goal` for the whole trial.
  static IntentSchedule constant(std::size_t goal);
  /// A scripted schedule. Throws `telos::InputError` naming `source` unless there are 1 to
  /// `kMaxSegments` entries, the first at time 0, times strictly increasing on the tick grid of
  /// `clock` and finite, goals < `goal_count`, and consecutive goals differ.
  static IntentSchedule scripted(std::span<const ScriptedIntent> entries, std::size_t goal_count,
                                 const Clock& clock, std::string_view source);
  /// A drawn schedule (see `IntentDrawOptions`). Throws `telos::InputError` on invalid options.
  /// Draws, in order: the initial goal (when not given), the change (Bernoulli), its time, its
  /// goal. With one goal there is never a change.
  static IntentSchedule drawn(const IntentDrawOptions& options, std::size_t goal_count,
                              const Clock& clock, std::string_view source, RandomStream& rng);

  /// The goal wanted at `tick` (ticks before the first segment get the first goal).
  [[nodiscard]] std::size_t goal_at(std::int64_t tick) const;
  [[nodiscard]] std::span<const IntentSegment> segments() const {
    return {segments_.data(), count_};
  }
  /// The number of changes of intent (segments − 1).
  [[nodiscard]] std::size_t changes() const { return count_ == 0 ? 0 : count_ - 1; }

 private:
  std::array<IntentSegment, kMaxSegments> segments_{};
  std::size_t count_ = 0;
};

}  // namespace telos::models
