#pragma once

#include <cstdint>

namespace telos {

/// Integer ticks of a fixed length. Time is always `tick * dt`, never an accumulated float.
class Clock {
 public:
  /// Default tick: 0.01 s (100 Hz, the rate at which a Kinova arm takes velocity commands).
  static constexpr double kDefaultDt = 0.01;

  /// @pre `dt_s > 0` and finite; otherwise throws `telos::InputError`.
  explicit Clock(double dt_s = kDefaultDt);

  [[nodiscard]] double dt() const { return dt_; }
  /// The time (s) of tick `tick`.
  [[nodiscard]] double time(std::int64_t tick) const { return static_cast<double>(tick) * dt_; }
  /// The number of whole ticks in `duration_s`, rounded to the nearest tick.
  [[nodiscard]] std::int64_t ticks(double duration_s) const;

 private:
  double dt_;
};

}  // namespace telos
