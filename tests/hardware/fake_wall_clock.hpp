#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "telos/hardware/wall_clock.hpp"

namespace telos::hardware::testing {

/// A wall clock under the test's control: time moves only when the test says (`advance`) or when
/// the pacer sleeps (to the deadline, plus `wake_latency_ns`).
class FakeWallClock final : public WallClock {
 public:
  std::int64_t now_ns() override { return now_; }
  void sleep_until_ns(std::int64_t deadline_ns) override {
    sleeps.push_back(deadline_ns);
    if (deadline_ns > now_) now_ = deadline_ns + wake_latency_ns;
    if (on_sleep) on_sleep();
  }
  void advance(std::int64_t ns) { now_ += ns; }

  std::int64_t wake_latency_ns = 0;
  std::vector<std::int64_t> sleeps;  ///< every deadline slept on
  std::function<void()> on_sleep;    ///< runs after each sleep (e.g. a simulated driver tick)

 private:
  std::int64_t now_ = 1'000'000'000;
};

}  // namespace telos::hardware::testing
