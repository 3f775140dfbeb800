#include "telos/hardware/arm_limits.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>

namespace telos::hardware {
namespace {

TEST(ArmLimits, DefaultsAreSpecSection0) {
  const ArmLimits l;
  // 36°/s = 0.6283185 rad/s, 48°/s = 0.8377580 rad/s.
  EXPECT_NEAR(l.max_speed[0], 0.6283185, 1e-7);
  EXPECT_NEAR(l.max_speed[2], 0.6283185, 1e-7);
  EXPECT_NEAR(l.max_speed[3], 0.8377580, 1e-7);
  EXPECT_DOUBLE_EQ(l.linear_speed, 0.2);
  EXPECT_NEAR(l.lower(1), 0.8726646, 1e-7);  // 50°
  EXPECT_NEAR(l.upper(2), 5.6723201, 1e-7);  // 325°
  // The continuous joints have no position limit at all (not a large finite sentinel).
  EXPECT_EQ(l.lower(0), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(l.upper(5), std::numeric_limits<double>::infinity());
}

TEST(ArmLimits, JointCommandWithinLimitsPassesUnflagged) {
  const SafeCommand s = make_safe(CommandMode::kJoint, {0.1, -0.2, 0.6, 0.8, 0, 0}, 0.5, {});
  EXPECT_EQ(s.flags, 0);
  EXPECT_DOUBLE_EQ(s.velocity[2], 0.6);
  EXPECT_DOUBLE_EQ(s.gripper_rate, 0.5);
}

TEST(ArmLimits, TooFastJointCommandIsScaledKeepingItsDirection) {
  // j1 asks 1.2566 rad/s = 72°/s, twice its 36°/s limit; j4 asks 0.4 rad/s. The worst ratio is 2,
  // so everything halves: j1 → 0.6283 (its limit), j4 → 0.2.
  const SafeCommand s = make_safe(CommandMode::kJoint, {72 * kDegree, 0, 0, 0.4, 0, 0}, 0.0, {});
  EXPECT_EQ(s.flags, command_flags::kClamped);
  EXPECT_NEAR(s.velocity[0], 36 * kDegree, 1e-12);
  EXPECT_NEAR(s.velocity[3], 0.2, 1e-12);
}

TEST(ArmLimits, CartesianLinearAndAngularAreScaledSeparately) {
  // v = (0.3, 0.4, 0) has norm 0.5 → scaled to 0.2: (0.12, 0.16, 0). w = (0, 0, 0.25) is fine.
  const SafeCommand s = make_safe(CommandMode::kCartesian, {0.3, 0.4, 0, 0, 0, 0.25}, 0.0, {});
  EXPECT_EQ(s.flags, command_flags::kClamped);
  EXPECT_NEAR(s.velocity[0], 0.12, 1e-12);
  EXPECT_NEAR(s.velocity[1], 0.16, 1e-12);
  EXPECT_DOUBLE_EQ(s.velocity[5], 0.25);
}

TEST(ArmLimits, NonFiniteAnywhereGivesZeroAndAFlag) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const SafeCommand a = make_safe(CommandMode::kJoint, {0.1, nan, 0, 0, 0, 0}, 0.0, {});
  EXPECT_EQ(a.flags, command_flags::kNonFinite);
  for (const double v : a.velocity) EXPECT_EQ(v, 0.0);
  const SafeCommand b = make_safe(CommandMode::kCartesian, {0.1, 0, 0, 0, 0, 0},
                                  std::numeric_limits<double>::infinity(), {});
  EXPECT_EQ(b.flags, command_flags::kNonFinite);
  EXPECT_EQ(b.velocity[0], 0.0);
  EXPECT_EQ(b.gripper_rate, 0.0);
}

TEST(ArmLimits, GripperRateIsClampedOnItsOwn) {
  const SafeCommand s = make_safe(CommandMode::kJoint, {}, -3.0, {});
  EXPECT_EQ(s.flags, command_flags::kClamped);
  EXPECT_DOUBLE_EQ(s.gripper_rate, -1.0);
}

rc::Gen<double> any_value() {
  return rc::gen::oneOf(
      rc::gen::map(rc::gen::inRange(-100000, 100000), [](int i) { return i * 1e-3; }),
      rc::gen::element(std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity(), 1e300));
}

RC_GTEST_PROP(ArmLimitsProperty, OutputIsAlwaysFiniteAndWithinLimits, ()) {
  std::array<double, 6> v{};
  for (double& x : v) x = *any_value();
  const double g = *any_value();
  const auto mode = *rc::gen::element(CommandMode::kJoint, CommandMode::kCartesian);
  const ArmLimits l;
  const SafeCommand s = make_safe(mode, v, g, l);
  for (const double x : s.velocity) RC_ASSERT(std::isfinite(x));
  RC_ASSERT(std::abs(s.gripper_rate) <= l.gripper_max_rate);
  if (mode == CommandMode::kJoint) {
    for (std::size_t i = 0; i < 6; ++i)
      RC_ASSERT(std::abs(s.velocity[i]) <= l.max_speed[static_cast<Eigen::Index>(i)]);
  } else {
    RC_ASSERT(std::hypot(s.velocity[0], s.velocity[1], s.velocity[2]) <=
              l.linear_speed * (1 + 1e-12));
    RC_ASSERT(std::hypot(s.velocity[3], s.velocity[4], s.velocity[5]) <=
              l.angular_speed * (1 + 1e-12));
  }
  // Unflagged means untouched.
  if (s.flags == 0) {
    RC_ASSERT(s.velocity == v);
    RC_ASSERT(s.gripper_rate == g);
  }
}

}  // namespace
}  // namespace telos::hardware
