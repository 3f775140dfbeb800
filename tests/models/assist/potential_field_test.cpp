#include "telos/models/assist/potential_field.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "telos/core/random_stream.hpp"

namespace telos::models {
namespace {

std::vector<Goal> goals(Vec3 a, Vec3 b) {
  std::vector<Goal> g(2);
  g[0].name = "a";
  g[0].pose.position = a;
  g[1].name = "b";
  g[1].pose.position = b;
  return g;
}

TEST(PotentialField, AttractionWithinTheSpeedLimit) {
  // k_a = 1/s: 0.1 m away gives 0.1 m/s, under v_max = 0.15 m/s; the other goal is 1 m away
  // (outside ρ0 = 0.15 m) and does not repel.
  const auto g = goals(Vec3(0.1, 0, 0), Vec3(-1, 0, 0));
  const Twist u = potential_field_twist(Pose{}, g, 0, {});
  EXPECT_NEAR(u[0], 0.1, 1e-15);
  EXPECT_EQ(u.segment<2>(1), Eigen::Vector2d::Zero());
  EXPECT_EQ(u.tail<3>(), Vec3::Zero());
  // 1 m away: 1 m/s scaled down to 0.15 m/s.
  const Twist far = potential_field_twist(Pose{}, g, 1, {});
  EXPECT_NEAR(far.head<3>().norm(), 0.15, 1e-15);
  EXPECT_NEAR(far[0], -0.15, 1e-15);
}

TEST(PotentialField, RepulsionInsideRho0) {
  // Goal at (0.1, 0, 0), a repeller 0.1 m behind along −x: ρ = 0.1 < 0.15.
  // v_o = k_r (1/ρ − 1/ρ0)/ρ² · (p − o)/ρ = 2e−5 · (10 − 6.667)/0.01 = 6.667e−3 m/s along +x.
  const auto g = goals(Vec3(0.1, 0, 0), Vec3(-0.1, 0, 0));
  const Twist u = potential_field_twist(Pose{}, g, 0, {});
  const double vo = 2e-5 * (1.0 / 0.1 - 1.0 / 0.15) / (0.1 * 0.1);
  EXPECT_NEAR(u[0], 0.1 + vo, 1e-15);
  // An obstacle listed explicitly acts the same way.
  const std::vector<Vec3> obstacles = {Vec3(0, -0.1, 0)};
  const Twist w = potential_field_twist(Pose{}, g, 0, obstacles);
  EXPECT_NEAR(w[1], vo, 1e-15);
}

TEST(PotentialField, RotationTowardTheGoalOrientation) {
  auto g = goals(Vec3(0, 0, 0), Vec3(1, 1, 1));
  // 0.3 rad about z: w = k_w · 0.3 = 0.3 rad/s about z (under w_max = 0.5).
  g[0].pose.orientation = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
  const Twist u = potential_field_twist(Pose{}, g, 0, {});
  EXPECT_NEAR(u[5], 0.3, 1e-12);
  EXPECT_NEAR(u.segment<2>(3).norm(), 0.0, 1e-12);
  // π − 0.1 rad about x: k_w · 3.04 rad/s, capped at w_max = 0.5 rad/s, still about x.
  g[0].pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi - 0.1, Vec3::UnitX()));
  const Twist v = potential_field_twist(Pose{}, g, 0, {});
  EXPECT_NEAR(v.tail<3>().norm(), 0.5, 1e-12);
  EXPECT_NEAR(v[3], 0.5, 1e-12);
  PotentialFieldConfig no_rotation;
  no_rotation.rotation = false;
  EXPECT_EQ(potential_field_twist(Pose{}, g, 0, {}, no_rotation).tail<3>(), Vec3::Zero());
}

TEST(PotentialField, RotationErrorTakesTheShortWay) {
  const Quat a(Eigen::AngleAxisd(0.2, Vec3::UnitY()));
  const Quat b(Eigen::AngleAxisd(-0.3, Vec3::UnitY()));
  EXPECT_NEAR(rotation_error(a, b).y(), -0.5, 1e-12);
  // The same rotation written with the opposite quaternion sign.
  const Quat minus_b(-b.w(), -b.x(), -b.y(), -b.z());
  EXPECT_NEAR(rotation_error(a, minus_b).y(), -0.5, 1e-12);
}

// The batch finds the repellers within ρ0 once instead of looking at all n − 1 per goal; it
// must give every goal's twist bit for bit as the one-goal function does, whatever the goals'
// crowding around the end effector (more repellers than one stack chunk included), obstacles,
// repellers exactly at the end effector, and a zero attraction gain (whose −0 components the
// one-goal sum turns into +0).
RC_GTEST_PROP(PotentialField, BatchEqualsOneGoalAtATimeBitForBit, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const auto n = static_cast<std::size_t>(1 + rng.below(80));
  const double spread = rng.uniform() < 0.5 ? 0.1 : 0.6;  // crowded or sparse
  Pose ee;
  ee.position = Vec3(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(0.0, 0.3));
  ee.orientation =
      Quat(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
          .normalized();
  std::vector<Goal> g(n);
  for (std::size_t i = 0; i < n; ++i) {
    g[i].name = "g" + std::to_string(i);
    g[i].pose.position =
        rng.uniform() < 0.05
            ? ee.position
            : Vec3(ee.position +
                   spread * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)));
  }
  std::vector<Vec3> obstacles(static_cast<std::size_t>(rng.below(6)));
  for (auto& o : obstacles) {
    o = ee.position + 0.2 * Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
  }
  PotentialFieldConfig c;
  if (rng.uniform() < 0.2) c.k_attract = 0.0;
  c.rotation = rng.uniform() < 0.8;
  std::vector<Twist> batch(n);
  potential_field_twists(ee, g, obstacles, c, batch);
  for (std::size_t i = 0; i < n; ++i) {
    const Twist one = potential_field_twist(ee, g, i, obstacles, c);
    RC_ASSERT(std::memcmp(one.data(), batch[i].data(), sizeof(double) * 6) == 0);
  }
}

}  // namespace
}  // namespace telos::models
