#include "telos/models/robot/joint_limits.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>
#include <iterator>
#include <numbers>

#include "telos/core/random_stream.hpp"

namespace telos::models {
namespace {

using std::numbers::pi;

TEST(JointLimits, DefaultsAreKinovas) {
  // docs/robot.md: 36°/s = 0.628319 rad/s on j1–j3, 48°/s = 0.837758 rad/s on j4–j6;
  // j2 ∈ [50°, 310°] = [0.872665, 5.410521], j3 ∈ [35°, 325°] = [0.610865, 5.672320].
  const JointLimits l;
  EXPECT_NEAR(l.max_speed[0], 0.628319, 1e-6);
  EXPECT_NEAR(l.max_speed[2], 0.628319, 1e-6);
  EXPECT_NEAR(l.max_speed[3], 0.837758, 1e-6);
  EXPECT_NEAR(l.max_speed[5], 0.837758, 1e-6);
  EXPECT_NEAR(l.lower(1), 0.872665, 1e-6);
  EXPECT_NEAR(l.upper(1), 5.410521, 1e-6);
  EXPECT_NEAR(l.lower(2), 0.610865, 1e-6);
  EXPECT_NEAR(l.upper(2), 5.672320, 1e-6);
  EXPECT_TRUE(std::isinf(l.lower(0)) && std::isinf(l.upper(5)));
  Joints q = Joints::Constant(3.0);
  EXPECT_TRUE(l.within(q));
  q[2] = 0.5;
  EXPECT_FALSE(l.within(q));
}

TEST(JointLimits, WrapAndDifferenceGoTheShortWay) {
  EXPECT_NEAR(wrap_angle(-0.1), 2.0 * pi - 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2.0 * pi, 1e-12);
  EXPECT_EQ(wrap_angle(-1e-18), 0.0);  // would round to 2π
  Joints from = Joints::Constant(3.0);
  Joints to = Joints::Constant(3.0);
  from[0] = 6.2;
  to[0] = 0.1;  // j1 continuous: +0.183 the short way, not −6.1
  from[1] = 1.0;
  to[1] = 5.0;  // j2 bounded: the whole +4
  const Joints d = joint_difference(to, from);
  EXPECT_NEAR(d[0], 0.1 + 2.0 * pi - 6.2, 1e-12);
  EXPECT_NEAR(d[1], 4.0, 1e-12);
  const Joints mid = interpolate_joints(from, to, 0.5);
  EXPECT_NEAR(mid[0], wrap_angle(6.2 + 0.5 * d[0]), 1e-12);
  EXPECT_NEAR(mid[1], 3.0, 1e-12);
}

RC_GTEST_PROP(JointLimits, WrappedJointsStayInRangeAndKeepTheirAngle, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const double a = rng.uniform(-1e4, 1e4) * (rng.bernoulli(0.5) ? 1.0 : 1e-3);
  const double w = wrap_angle(a);
  RC_ASSERT(w >= 0.0 && w < 2.0 * pi);
  RC_ASSERT(std::abs(std::sin(w) - std::sin(a)) < 1e-9 &&
            std::abs(std::cos(w) - std::cos(a)) < 1e-9);
  const double d = wrap_difference(a);
  RC_ASSERT(d >= -pi && d < pi);
}

// wrap_angle and wrap_difference answer an angle already in range without fmod: the same bits as
// the remainder they are defined by (fmod, then one turn added to a negative remainder, 2π
// itself read as 0), for angles in range, at its ends, just outside it and far away.
RC_GTEST_PROP(JointLimits, WrappingIsTheRemainderBitForBit, (std::uint64_t seed)) {
  RandomStream rng(seed);
  constexpr double kTurn = 2.0 * pi;
  const double pick[] = {rng.uniform(0.0, kTurn),
                         rng.uniform(-0.01, 0.01),
                         kTurn + rng.uniform(-0.01, 0.01),
                         rng.uniform(-1e4, 1e4),
                         0.0,
                         -0.0,
                         std::nextafter(kTurn, 0.0),
                         kTurn,
                         -pi,
                         std::nextafter(pi, 0.0),
                         pi};
  const double a = pick[rng.below(std::size(pick))];
  const auto remainder = [&](double x) {
    double w = std::fmod(x, kTurn);
    if (w < 0.0) w += kTurn;
    if (w >= kTurn) w = 0.0;
    return w;
  };
  const double w = wrap_angle(a);
  const double expected_w = remainder(a);
  RC_ASSERT(std::memcmp(&w, &expected_w, sizeof(double)) == 0);
  const double d = wrap_difference(a);
  const double expected_d = remainder(a + pi) - pi;
  RC_ASSERT(std::memcmp(&d, &expected_d, sizeof(double)) == 0);
}

}  // namespace
}  // namespace telos::models
