#include "telos/core/clock.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "telos/core/input_error.hpp"

namespace telos {
namespace {

TEST(Clock, TimeIsTickTimesDtNotAnAccumulatedSum) {
  const Clock clock(0.01);
  double accumulated = 0.0;
  for (int i = 0; i < 100000; ++i) accumulated += 0.01;
  EXPECT_EQ(clock.time(100000), 100000 * 0.01);
  EXPECT_NE(accumulated, clock.time(100000));  // why time is never accumulated
  EXPECT_EQ(clock.ticks(2.0), 200);
  EXPECT_EQ(clock.ticks(0.004), 0);
  EXPECT_EQ(clock.ticks(0.006), 1);
}

TEST(Clock, RejectsNonPositiveOrNonFiniteDt) {
  EXPECT_THROW(Clock(0.0), InputError);
  EXPECT_THROW(Clock(-0.01), InputError);
  EXPECT_THROW(Clock(std::numeric_limits<double>::quiet_NaN()), InputError);
  EXPECT_THROW(Clock(std::numeric_limits<double>::infinity()), InputError);
}

}  // namespace
}  // namespace telos
