#pragma once

#include <cstdint>

namespace telos::hardware {

/// A monotonic wall clock the pacer can read and sleep on. Only hardware-in-the-loop code reads a
/// wall clock; simulation never does.
class WallClock {
 public:
  virtual ~WallClock() = default;
  /// Nanoseconds on a monotonic time line (arbitrary origin).
  [[nodiscard]] virtual std::int64_t now_ns() = 0;
  /// Sleeps until `now_ns() >= deadline_ns` (returns at once if it already is).
  virtual void sleep_until_ns(std::int64_t deadline_ns) = 0;
};

/// CLOCK_MONOTONIC, with absolute-deadline sleeps (clock_nanosleep TIMER_ABSTIME, resumed after
/// signals), so that sleeping never accumulates drift.
class MonotonicClock final : public WallClock {
 public:
  [[nodiscard]] std::int64_t now_ns() override;
  void sleep_until_ns(std::int64_t deadline_ns) override;
};

/// The process's shared `MonotonicClock`.
[[nodiscard]] WallClock& monotonic_clock();

}  // namespace telos::hardware
