#pragma once

#include <cstdint>

namespace telos {

/// How often a component updates: on every tick `t` with `t % period == offset`.
/// A bad rate (period < 1, offset outside [0, period)) cannot be constructed.
class Rate {
 public:
  /// Every tick.
  constexpr Rate() = default;
  /// @pre `period >= 1` and `0 <= offset < period`; otherwise throws `telos::InputError`.
  static Rate every(std::int64_t period, std::int64_t offset = 0);

  [[nodiscard]] constexpr std::int64_t period() const { return period_; }
  [[nodiscard]] constexpr std::int64_t offset() const { return offset_; }
  /// True when a component with this rate updates on `tick` (`tick >= 0`).
  [[nodiscard]] constexpr bool fires(std::int64_t tick) const { return tick % period_ == offset_; }

 private:
  constexpr Rate(std::int64_t period, std::int64_t offset) : period_(period), offset_(offset) {}
  std::int64_t period_ = 1;
  std::int64_t offset_ = 0;
};

}  // namespace telos
