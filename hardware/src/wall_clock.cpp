#include "telos/hardware/wall_clock.hpp"

#include <cerrno>
#include <ctime>

#include "telos/core/check.hpp"

namespace telos::hardware {

std::int64_t MonotonicClock::now_ns() {
  timespec ts{};
  TELOS_CHECK(clock_gettime(CLOCK_MONOTONIC, &ts) == 0, "CLOCK_MONOTONIC unavailable");
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void MonotonicClock::sleep_until_ns(std::int64_t deadline_ns) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(deadline_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(deadline_ns % 1'000'000'000);
  // An absolute deadline: a signal interrupts the sleep, and resuming it loses nothing.
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

WallClock& monotonic_clock() {
  static MonotonicClock clock;
  return clock;
}

}  // namespace telos::hardware
