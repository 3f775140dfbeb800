#include "telos/hardware/pacer.hpp"

#include <gtest/gtest.h>

#include "fake_wall_clock.hpp"
#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

using testing::FakeWallClock;
constexpr std::int64_t kMs = 1'000'000;

TEST(Pacer, DeadlinesAreAbsoluteMultiplesOfDt) {
  FakeWallClock clock;
  const std::int64_t t0 = clock.now_ns();
  Pacer pacer({.dt_s = 0.01}, clock);
  EXPECT_EQ(pacer.next().tick, 0);
  for (int k = 1; k <= 5; ++k) {
    clock.advance(3 * kMs);  // 3 ms of work per tick
    const TickSlot s = pacer.next();
    EXPECT_EQ(s.tick, k);
    EXPECT_EQ(s.lateness_s, 0.0);
    EXPECT_FALSE(s.overrun);
  }
  // Deadlines t0 + 10 ms, + 20 ms, …: work time does not push them (no drift).
  ASSERT_EQ(clock.sleeps.size(), 5U);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(clock.sleeps[i], t0 + static_cast<std::int64_t>(i + 1) * 10 * kMs);
  }
}

TEST(Pacer, ALateTickIsAnOverrunWithItsLateness) {
  FakeWallClock clock;
  clock.wake_latency_ns = 200'000;  // every wake-up 0.2 ms late: under the 1 ms threshold
  Pacer pacer({.dt_s = 0.01, .overrun_threshold_s = 0.001}, clock);
  pacer.next();
  EXPECT_FALSE(pacer.next().overrun);
  clock.advance(14 * kMs);  // this tick's work takes 14 ms: the next one starts ~4.2 ms late
  const TickSlot late = pacer.next();
  EXPECT_TRUE(late.overrun);
  EXPECT_NEAR(late.lateness_s, 0.0042, 1e-9);
  EXPECT_EQ(late.slip, 0) << "less than one whole tick lost";
  const TimingReport r = pacer.report();
  EXPECT_EQ(r.ticks, 3);
  EXPECT_EQ(r.overruns, 1);
  EXPECT_EQ(r.lateness.count, 2);
  EXPECT_NEAR(r.lateness.max_s, 0.0042, 1e-9);
}

TEST(Pacer, AStallSlipsTheScheduleInsteadOfBursting) {
  FakeWallClock clock;
  const std::int64_t t0 = clock.now_ns();
  Pacer pacer({.dt_s = 0.01, .max_ticks_behind = 10}, clock);
  pacer.next();             // tick 0 at t0
  clock.advance(35 * kMs);  // a 35 ms stall: tick 1 (due t0+10) starts 25 ms late
  const TickSlot s1 = pacer.next();
  EXPECT_EQ(s1.tick, 1);
  EXPECT_NEAR(s1.lateness_s, 0.025, 1e-12);
  EXPECT_EQ(s1.slip, 2);  // two whole ticks given up
  EXPECT_FALSE(s1.stop);
  // Tick 2 is due at t0 + (2 + 2) * 10 ms = t0 + 40 ms, after now (t0 + 35 ms): it waits.
  const TickSlot s2 = pacer.next();
  EXPECT_EQ(clock.sleeps.back(), t0 + 40 * kMs);
  EXPECT_EQ(s2.lateness_s, 0.0);
}

TEST(Pacer, StopsOnceMoreThanTheLimitIsLost) {
  FakeWallClock clock;
  Pacer pacer({.dt_s = 0.01, .max_ticks_behind = 3}, clock);
  pacer.next();
  clock.advance(40 * kMs);  // 30 ms late: 3 lost, at the limit, not beyond
  EXPECT_FALSE(pacer.next().stop);
  clock.advance(20 * kMs);  // tick 2 due at t0 + (2 + 3) * 10 = +50, now +60: 1 more lost → 4
  const TickSlot s = pacer.next();
  EXPECT_EQ(s.slip, 4);
  EXPECT_TRUE(s.stop);
  EXPECT_TRUE(pacer.next().stop) << "stays stopped";
  EXPECT_TRUE(pacer.report().fell_behind);
}

TEST(Pacer, RejectsBadOptions) {
  EXPECT_THROW(Pacer({.dt_s = 0.0}), InputError);
  EXPECT_THROW(Pacer({.dt_s = -1.0}), InputError);
  EXPECT_THROW(Pacer({.dt_s = 0.01, .overrun_threshold_s = -1}), InputError);
  EXPECT_THROW(Pacer({.dt_s = 0.01, .max_ticks_behind = -1}), InputError);
}

TEST(Pacer, RealClockKeepsTimeAt100Hz) {
  // 30 ticks at 100 Hz on the real clock: tick 30 starts 300 ms after tick 0, never earlier.
  Pacer pacer({.dt_s = 0.01, .max_ticks_behind = 1000});
  auto& clock = monotonic_clock();
  pacer.next();
  const std::int64_t t0 = clock.now_ns();
  for (int i = 0; i < 30; ++i) pacer.next();
  const std::int64_t elapsed = clock.now_ns() - t0;
  const TimingReport r = pacer.report();
  EXPECT_GE(elapsed, 300 * kMs - 1 * kMs);
  // Generous on a shared 2-core machine: the slip makes up whole ticks lost to load.
  EXPECT_LE(elapsed, (300 + 10 * r.slip + 50) * kMs);
  EXPECT_EQ(r.ticks, 31);
  EXPECT_GE(r.lateness.p99_s, 0.0);
}

}  // namespace
}  // namespace telos::hardware
