#include "telos/models/robot/resolved_rate_controller.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>

#include "models/robot/arm_test_support.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

constexpr double kDt = 0.01;
using std::numbers::pi;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const Joints kHome = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();

double manipulability(const Joints& q) {
  return std::abs(MicoKinematics().jacobian(q).partialPivLu().determinant());
}

TEST(ResolvedRateController, SmallTwistAtHomeIsRealisedExactly) {
  // Home has w = |det J| ≈ 3e-3 > w₀ = 1e-3: no damping, so J q̇ = twist exactly. (This twist
  // needs 0.47 rad/s on j5, within its 0.84 rad/s.)
  const ResolvedRateController c;
  Twist t;
  t << 0.025, -0.01, 0.015, 0.05, 0.0, -0.05;
  const JointCommand cmd = c.command({kHome, 0.0}, {t, 0.0}, kDt);
  EXPECT_EQ(cmd.damping, 0.0);
  EXPECT_EQ(cmd.scale, 1.0);
  EXPECT_LT((c.kinematics().jacobian(kHome) * cmd.qdot - t).norm(), 1e-9);
}

TEST(ResolvedRateController, DampingGrowsAtASingularity) {
  // Straight up (q = (0, π, π, 0, 0, 0)) joints 1 and 6 share an axis: det J = 0, so λ = λ_max.
  const ResolvedRateController c;
  const Joints up = (Joints() << 0.0, pi, pi, 0.0, 0.0, 0.0).finished();
  Twist t = Twist::Zero();
  t[0] = 0.05;
  const JointCommand cmd = c.command({up, 0.0}, {t, 0.0}, kDt);
  EXPECT_NEAR(cmd.damping, c.options().max_damping, 1e-6);
  EXPECT_TRUE(cmd.qdot.allFinite());
}

TEST(ResolvedRateController, HugeTwistIsScaledKeepingItsDirection) {
  const ResolvedRateController c;
  Twist small;
  small << 0.01, 0.004, -0.006, 0.02, 0.01, 0.0;
  const JointCommand a = c.command({kHome, 0.0}, {small, 0.0}, kDt);
  const JointCommand b = c.command({kHome, 0.0}, {small * 1e200, 0.0}, kDt);
  EXPECT_LT(b.scale, 1.0);
  const double cosine = a.qdot.dot(b.qdot) / (a.qdot.norm() * b.qdot.norm());
  EXPECT_NEAR(cosine, 1.0, 1e-12);
  // The binding limit is met with equality by some joint or by the linear speed.
  const JointLimits l;
  const double joint_ratio = (b.qdot.cwiseAbs().array() / l.max_speed.array()).maxCoeff();
  const double linear = (c.kinematics().jacobian(kHome).topRows<3>() * b.qdot).norm();
  EXPECT_NEAR(std::max(joint_ratio, linear / 0.2), 1.0, 1e-9);
}

TEST(ResolvedRateController, CartesianSpeedIsCappedAtTwentyCentimetresPerSecond) {
  const ResolvedRateController c;
  Twist t = Twist::Zero();
  t[2] = 1.0;  // 1 m/s up
  const JointCommand cmd = c.command({kHome, 0.0}, {t, 0.0}, kDt);
  const Twist achieved = c.kinematics().jacobian(kHome) * cmd.qdot;
  EXPECT_LE(achieved.head<3>().norm(), 0.2 + 1e-12);
  EXPECT_GT(achieved.z(), 0.0);
}

TEST(ResolvedRateController, BoundedJointStopsExactlyAtItsLimit) {
  // j2 is 0.001 rad below 310°; asked for +0.5 rad/s it may only move 0.001 rad in the tick,
  // i.e. 0.1 rad/s, and afterwards not at all.
  const ResolvedRateController c;
  const JointLimits l;
  ArmState s{kHome, 0.0};
  s.q[1] = l.j2_max - 0.001;
  Joints qdot = Joints::Zero();
  qdot[1] = 0.5;
  const JointCommand first = c.limit(s, qdot, 0.0, kDt);
  EXPECT_TRUE(first.stopped_at_limit);
  EXPECT_NEAR(first.qdot[1], 0.1, 1e-9);
  s = c.integrate(s, first, kDt);
  EXPECT_EQ(s.q[1], l.j2_max);
  const JointCommand second = c.limit(s, qdot, 0.0, kDt);
  EXPECT_EQ(second.qdot[1], 0.0);
  // Moving away from the limit is allowed.
  qdot[1] = -0.5;
  EXPECT_NEAR(c.limit(s, qdot, 0.0, kDt).qdot[1], -0.5, 1e-12);
}

TEST(ResolvedRateController, AJointLockedNearItsLimitIsReportedAsStopped) {
  // j2 0.003 rad below 310°, within one tick at full speed (0.628 rad/s · 0.01 s = 0.0063 rad).
  // The twist that j2 alone makes at 0.01 rad/s is solved by j2 moving up: toward the limit, so
  // j2 is locked, the others do what they can, and the achieved twist differs from the command:
  // a limit changed it, and the command says so (the property of achieved twists relies on it).
  const ResolvedRateController c;
  const JointLimits l;
  ArmState s{kHome, 0.0};
  s.q[1] = l.j2_max - 0.003;
  Joints up = Joints::Zero();
  up[1] = 0.01;
  const Twist t = c.kinematics().jacobian(s.q) * up;
  const JointCommand cmd = c.command(s, {t, 0.0}, kDt);
  EXPECT_EQ(cmd.qdot[1], 0.0);
  EXPECT_TRUE(cmd.stopped_at_limit);
  EXPECT_EQ(cmd.scale, 1.0);
  EXPECT_GT((c.kinematics().jacobian(s.q) * cmd.qdot - t).norm(), 0.01 * t.norm());
  // Away from the limit the same twist is realised exactly, and nothing is reported.
  s.q[1] = l.j2_max - 0.1;
  const Twist far = c.kinematics().jacobian(s.q) * up;
  const JointCommand free = c.command(s, {far, 0.0}, kDt);
  EXPECT_FALSE(free.stopped_at_limit);
  EXPECT_LT((c.kinematics().jacobian(s.q) * free.qdot - far).norm(), 1e-9);
}

TEST(ResolvedRateController, ContinuousJointsWrapIntoZeroToTwoPi) {
  const ResolvedRateController c;
  ArmState s{kHome, 0.0};
  s.q[0] = 2.0 * pi - 0.001;
  Joints qdot = Joints::Zero();
  qdot[0] = 0.5;  // +0.005 rad in a tick: lands at 0.004
  s = c.integrate(s, c.limit(s, qdot, 0.0, kDt), kDt);
  EXPECT_NEAR(s.q[0], 0.004, 1e-12);
}

TEST(ResolvedRateController, GripperClosesAtFiniteSpeedAndStaysInRange) {
  // Finger speed 1 closure/s: a huge rate closes 0.01 per 10 ms tick, fully in 100 ticks.
  const ResolvedRateController c;
  ArmState s{kHome, 0.0};
  ArmCommand cmd;
  cmd.gripper_rate = 1e9;
  s = c.step(s, cmd, kDt);
  EXPECT_NEAR(s.gripper, 0.01, 1e-12);
  for (int i = 0; i < 150; ++i) s = c.step(s, cmd, kDt);
  EXPECT_EQ(s.gripper, 1.0);
  cmd.gripper_rate = -0.5;
  s = c.step(s, cmd, kDt);
  EXPECT_NEAR(s.gripper, 0.995, 1e-12);
}

TEST(ResolvedRateController, NanOrInfiniteCommandsAreRejectedNamingTheTick) {
  const ResolvedRateController c;
  for (int i = 0; i < 7; ++i) {
    for (const double bad : {kNan, kInf, -kInf}) {
      ArmCommand cmd;
      if (i < 6) {
        cmd.twist[i] = bad;
      } else {
        cmd.gripper_rate = bad;
      }
      try {
        (void)c.step({kHome, 0.0}, cmd, kDt, 42);
        ADD_FAILURE() << "accepted a non-finite command";
      } catch (const InputError& e) {
        EXPECT_EQ(e.where().tick, 42);
        EXPECT_NE(std::string(e.what()).find("tick 42"), std::string::npos) << e.what();
      }
    }
  }
  Joints qdot = Joints::Zero();
  qdot[3] = kNan;
  EXPECT_THROW((void)c.limit({kHome, 0.0}, qdot, 0.0, kDt, 7), InputError);
}

TEST(ResolvedRateController, BadOptionsAreRejected) {
  ResolvedRateOptions o;
  o.max_linear_speed = 0.0;
  EXPECT_THROW(ResolvedRateController{o}, InputError);
  o = {};
  o.limits.max_speed[4] = kNan;
  EXPECT_THROW(ResolvedRateController{o}, InputError);
}

RC_GTEST_PROP(ResolvedRateController, AchievedTwistMatchesCommandAwayFromSingularities,
              (std::uint64_t seed)) {
  RandomStream rng(seed);
  const ResolvedRateController c;
  const Joints q = telos::testing::random_configuration(rng);
  RC_PRE(manipulability(q) > 2.0 * c.options().manipulability_threshold);
  Twist t;
  for (int i = 0; i < 3; ++i) t[i] = rng.uniform(-0.02, 0.02);
  for (int i = 3; i < 6; ++i) t[i] = rng.uniform(-0.05, 0.05);
  const JointCommand cmd = c.command({q, 0.0}, {t, 0.0}, kDt);
  RC_PRE(cmd.scale == 1.0 && !cmd.stopped_at_limit);  // a limit is meant to change the twist
  const Twist achieved = c.kinematics().jacobian(q) * cmd.qdot;
  RC_ASSERT((achieved - t).norm() <= 0.01 * t.norm());
}

// `command` skips the LU determinant when the pivots of J Jᵀ show |det J| >= w0: they must never
// do so for a configuration whose LU determinant is below w0 (the damping would differ). Random
// configurations, some pulled toward the stretched elbow (q3 = π) by up to twelve orders of
// magnitude, against thresholds from a tenth to ten times their own manipulability.
RC_GTEST_PROP(ResolvedRateController, PivotsNeverVouchForAConfigurationTheLuFindsBelowTheThreshold,
              (std::uint64_t seed)) {
  RandomStream rng(seed);
  Joints q = telos::testing::random_configuration(rng);
  if (rng.bernoulli(0.5)) q[2] = pi + std::pow(10.0, rng.uniform(-12.0, 0.0)) * (q[2] - pi);
  const Jacobian j = MicoKinematics().jacobian(q);
  const double w = std::abs(j.partialPivLu().determinant());
  const double w0 = rng.bernoulli(0.2) ? std::pow(10.0, rng.uniform(-9.0, -1.0))
                                       : w * std::pow(10.0, rng.uniform(-1.0, 1.0));
  RC_PRE(w0 > 0.0);
  const Eigen::Matrix<double, 6, 6> a = j * j.transpose();
  const auto factor = a.ldlt();
  const bool vouched = factor.info() == Eigen::Success &&
                       ResolvedRateController::pivots_show_manipulability(factor.vectorD(), w0);
  RC_CLASSIFY(vouched);
  if (vouched) RC_ASSERT(w >= w0);
}

// The controller's damping is the LU's: 0 at or above w0, λ_max (1 − w/w0) below it, whichever
// way `command` found w.
RC_GTEST_PROP(ResolvedRateController, DampingFollowsTheLuManipulability, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const ResolvedRateController c;
  Joints q = telos::testing::random_configuration(rng);
  if (rng.bernoulli(0.5)) q[2] = pi + std::pow(10.0, rng.uniform(-12.0, 0.0)) * (q[2] - pi);
  Twist t;
  for (int i = 0; i < 6; ++i) t[i] = rng.uniform(-0.05, 0.05);
  const JointCommand cmd = c.command({q, 0.0}, {t, 0.0}, kDt);
  const double w = manipulability(q);
  const double w0 = c.options().manipulability_threshold;
  const double expected = w < w0 ? c.options().max_damping * (1.0 - w / w0) : 0.0;
  RC_ASSERT(cmd.damping == expected);
}

RC_GTEST_PROP(ResolvedRateController, LimitsHoldForAnyFiniteCommand, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const ResolvedRateController c;
  const JointLimits& l = c.options().limits;
  ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
  // Sometimes exactly at a limit.
  if (rng.bernoulli(0.2)) s.q[1] = rng.bernoulli(0.5) ? l.j2_min : l.j2_max;
  if (rng.bernoulli(0.2)) s.q[2] = rng.bernoulli(0.5) ? l.j3_min : l.j3_max;
  ArmCommand cmd;
  const double magnitude = std::pow(10.0, rng.uniform(-6.0, 300.0));
  for (int i = 0; i < 6; ++i) cmd.twist[i] = magnitude * rng.uniform(-1.0, 1.0);
  cmd.gripper_rate = magnitude * rng.uniform(-1.0, 1.0);
  const JointCommand out = c.command(s, cmd, kDt);
  RC_ASSERT(out.qdot.allFinite());
  for (int i = 0; i < 6; ++i) RC_ASSERT(std::abs(out.qdot[i]) <= l.max_speed[i] * (1.0 + 1e-12));
  const double linear = (c.kinematics().jacobian(s.q).topRows<3>() * out.qdot).norm();
  RC_ASSERT(linear <= 0.2 * (1.0 + 1e-9));
  RC_ASSERT(std::abs(out.gripper_rate) <= l.gripper_max_rate * (1.0 + 1e-12));
  const ArmState next = c.integrate(s, out, kDt);
  RC_ASSERT(l.within(next.q));
  RC_ASSERT(next.gripper >= 0.0 && next.gripper <= 1.0);
  for (int i : {0, 3, 4, 5}) RC_ASSERT(next.q[i] >= 0.0 && next.q[i] < 2.0 * pi);
}

}  // namespace
}  // namespace telos::models
