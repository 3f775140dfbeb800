#include "telos/hardware/lateness_histogram.hpp"

#include <gtest/gtest.h>

namespace telos::hardware {
namespace {

TEST(LatenessHistogram, PercentilesOfAKnownSample) {
  LatenessHistogram h(1000);
  // 100 samples: 1, 2, …, 100 µs. p50 is the 50th = 50 µs, p99 the 99th = 99 µs, max 100 µs,
  // mean 50.5 µs.
  for (int i = 1; i <= 100; ++i) h.add(i * 1000);
  const LatenessStats s = h.stats();
  EXPECT_EQ(s.count, 100);
  EXPECT_NEAR(s.p50_s, 50e-6, 1e-12);
  EXPECT_NEAR(s.p99_s, 99e-6, 1e-12);
  EXPECT_NEAR(s.max_s, 100e-6, 1e-12);
  EXPECT_NEAR(s.mean_s, 50.5e-6, 1e-12);
}

TEST(LatenessHistogram, RoundsUpToTheMicrosecondAndKeepsTheExactMaximumBeyondRange) {
  LatenessHistogram h(10);
  h.add(1);           // 1 ns → the 1 µs bin
  h.add(-5);          // early counts as on time
  h.add(25'000'000);  // 25 ms: beyond the 10 µs range
  const LatenessStats s = h.stats();
  EXPECT_NEAR(s.p50_s, 1e-6, 1e-12);
  EXPECT_NEAR(s.p99_s, 0.025, 1e-12);
  EXPECT_NEAR(s.max_s, 0.025, 1e-12);
}

TEST(LatenessHistogram, EmptyIsAllZero) {
  const LatenessStats s = LatenessHistogram().stats();
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.p99_s, 0.0);
}

}  // namespace
}  // namespace telos::hardware
