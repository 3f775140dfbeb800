#include "telos/planners/reference_trajectory.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "models/robot/arm_test_support.hpp"
#include "planners/plan_test_support.hpp"

namespace telos::planners {
namespace {

TEST(ReferenceTrajectory, WristRollIsTimedByItsJointSpeed) {
  // Only j6 turns, by 0.4 rad, at half its 48°/s limit (0.418879 rad/s): 0.4 / 0.418879
  // = 0.954930 s, so 96 ticks of 10 ms plus the start sample. The end effector lies on j6's
  // axis, so it does not move: no arc length.
  const Joints a = testing::home_configuration();
  Joints b = a;
  b[5] += 0.4;
  const ReferenceTrajectory t({a, b}, TimingOptions{}, 1);
  EXPECT_NEAR(t.duration(), 0.954930, 1e-6);
  EXPECT_EQ(t.samples().size(), 97U);
  EXPECT_NEAR(t.arc_length(), 0.0, 1e-9);
  EXPECT_TRUE(t.samples().back().q.isApprox(models::wrap_joints(b)));
  EXPECT_NEAR(t.at_tick(48).q[5], a[5] + 0.418879 * 0.48, 1e-5);
  EXPECT_NEAR(t.samples().back().time_s, t.duration(), 1e-12);
}

TEST(ReferenceTrajectory, ShoulderSwingHasArcLengthOfACircle) {
  // j1 turns 0.2 rad at home: the end effector is r = |(0.2149, −0.2036)| = 0.29604 m from the
  // axis, so it travels 0.2 r = 0.059208 m. Joint time 0.2 / (0.5 · 0.628319) = 0.636620 s;
  // the 0.15 m/s cap would allow 0.39472 s, so the joint limit sets the pace.
  const Joints a = testing::home_configuration();
  Joints b = a;
  b[0] += 0.2;
  const ReferenceTrajectory t({a, b}, TimingOptions{}, 1);
  EXPECT_NEAR(t.duration(), 0.636620, 1e-6);
  EXPECT_NEAR(t.arc_length(), 0.059208, 2e-4);
  // Halfway along the arc is halfway in time (constant speed).
  EXPECT_NEAR(t.at_arc_length(0.5 * t.arc_length()).time_s, 0.5 * t.duration(), 0.01);
}

TEST(ReferenceTrajectory, ContinuousJointsGoTheShortWay) {
  Joints a = testing::home_configuration();
  Joints b = a;
  a[0] = 6.2;
  b[0] = 0.1;  // +0.183185 the short way
  const ReferenceTrajectory t({a, b}, TimingOptions{}, 1);
  EXPECT_NEAR(t.duration(), (0.1 + 2 * std::numbers::pi - 6.2) / (0.5 * 0.628319), 1e-5);
  for (const TrajectoryPoint& p : t.samples()) {
    EXPECT_TRUE(p.q[0] >= 6.2 || p.q[0] <= 0.1 + 1e-12) << p.q[0];
  }
}

TEST(ReferenceTrajectory, QueriesClampAndLookAhead) {
  const Joints a = testing::home_configuration();
  Joints b = a;
  b[0] += 0.3;
  b[1] += 0.2;
  const ReferenceTrajectory t({a, b}, TimingOptions{}, 1);
  EXPECT_EQ(t.at_tick(-5).time_s, 0.0);
  EXPECT_EQ(&t.at_tick(100000), &t.samples().back());
  EXPECT_TRUE(t.at_time(1e9).q.isApprox(t.samples().back().q));
  const std::size_t i = 20;
  EXPECT_EQ(t.nearest(t.samples()[i].q), i);
  EXPECT_EQ(t.nearest(t.samples()[i].end_effector.position), i);
  const TrajectoryPoint ahead = t.look_ahead(t.samples()[i].q, 0.02);
  EXPECT_NEAR(ahead.arc_length_m, t.samples()[i].arc_length_m + 0.02, 1e-9);
  EXPECT_GT(ahead.time_s, t.samples()[i].time_s);
  EXPECT_NEAR(t.look_ahead(std::size_t{0}, 100.0).arc_length_m, t.arc_length(), 1e-12);
  // An interpolated point lies between its neighbouring samples.
  const TrajectoryPoint mid = t.at_time(0.5 * (t.samples()[3].time_s + t.samples()[4].time_s));
  EXPECT_GT(mid.q[0], t.samples()[3].q[0]);
  EXPECT_LT(mid.q[0], t.samples()[4].q[0]);
}

// `least` to `least` + 4 random configurations.
std::vector<Joints> random_waypoints(RandomStream& rng, int least) {
  std::vector<Joints> waypoints;
  const int n = least + static_cast<int>(rng.below(5));
  for (int i = 0; i < n; ++i) waypoints.push_back(telos::testing::random_configuration(rng));
  return waypoints;
}

RC_GTEST_PROP(ReferenceTrajectory, SamplesNeverExceedTheJointSpeedLimits, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const std::vector<Joints> waypoints = random_waypoints(rng, 2);
  TimingOptions timing;
  timing.velocity_scale = rng.uniform(0.1, 1.0);
  const ReferenceTrajectory t(waypoints, timing, waypoints.size() - 1);
  const auto s = t.samples();
  for (std::size_t k = 1; k < s.size(); ++k) {
    const Joints d = models::joint_difference(s[k].q, s[k - 1].q);
    for (int i = 0; i < 6; ++i) {
      RC_ASSERT(std::abs(d[i]) <= timing.limits.max_speed[i] * t.dt() * (1.0 + 1e-9));
    }
    RC_ASSERT(s[k].arc_length_m >= s[k - 1].arc_length_m);
  }
  RC_ASSERT(s.front().q == models::wrap_joints(waypoints.front()));
  RC_ASSERT(s.back().q == models::wrap_joints(waypoints.back()));
}

// Bit for bit: the same doubles, not merely close ones.
bool same_bits(const TrajectoryPoint& a, const TrajectoryPoint& b) {
  return std::memcmp(&a.time_s, &b.time_s, sizeof(double)) == 0 &&
         std::memcmp(a.q.data(), b.q.data(), 6 * sizeof(double)) == 0 &&
         std::memcmp(a.end_effector.position.data(), b.end_effector.position.data(),
                     3 * sizeof(double)) == 0 &&
         std::memcmp(a.end_effector.orientation.coeffs().data(),
                     b.end_effector.orientation.coeffs().data(), 4 * sizeof(double)) == 0 &&
         std::memcmp(&a.arc_length_m, &b.arc_length_m, sizeof(double)) == 0;
}

RC_GTEST_PROP(ReferenceTrajectory, ARestoredTrajectoryAnswersEveryQueryBitForBit,
              (std::uint64_t seed)) {
  RandomStream rng(seed);
  const std::vector<Joints> waypoints = random_waypoints(rng, 1);
  TimingOptions timing;
  timing.velocity_scale = rng.uniform(0.1, 1.0);
  timing.dt_s = rng.uniform(0.002, 0.05);
  const std::size_t approach = rng.below(waypoints.size());
  const ReferenceTrajectory built(waypoints, timing, approach);
  const ReferenceTrajectory restored = ReferenceTrajectory::restore(
      built.waypoints(), built.waypoint_times(), built.approach_start(), built.dt(),
      {built.samples().begin(), built.samples().end()});
  RC_ASSERT(restored.waypoints() == built.waypoints());
  RC_ASSERT(restored.waypoint_times() == built.waypoint_times());
  RC_ASSERT(restored.approach_start() == built.approach_start());
  RC_ASSERT(restored.duration() == built.duration());
  RC_ASSERT(restored.samples().size() == built.samples().size());
  for (std::size_t k = 0; k < built.samples().size(); ++k) {
    RC_ASSERT(same_bits(restored.samples()[k], built.samples()[k]));
  }
  for (int i = 0; i < 8; ++i) {
    const double t = rng.uniform(-0.1, built.duration() + 0.1);
    const double s = rng.uniform(-0.01, built.arc_length() + 0.01);
    const Joints q = telos::testing::random_configuration(rng);
    RC_ASSERT(same_bits(restored.at_time(t), built.at_time(t)));
    RC_ASSERT(same_bits(restored.at_arc_length(s), built.at_arc_length(s)));
    RC_ASSERT(same_bits(restored.look_ahead(q, s), built.look_ahead(q, s)));
  }
}

TEST(ReferenceTrajectory, RestoreRefusesSamplesThatAreNotOnePerTick) {
  const Joints a = testing::home_configuration();
  Joints b = a;
  b[0] += 0.2;
  const ReferenceTrajectory t({a, b}, TimingOptions{}, 1);
  std::vector<TrajectoryPoint> fewer(t.samples().begin(), t.samples().end() - 1);
  EXPECT_DEATH((void)ReferenceTrajectory::restore(t.waypoints(), t.waypoint_times(), 1, t.dt(),
                                                  std::move(fewer)),
               "one sample per tick");
  std::vector<TrajectoryPoint> shifted(t.samples().begin(), t.samples().end());
  shifted[3].time_s += 1e-6;
  EXPECT_DEATH((void)ReferenceTrajectory::restore(t.waypoints(), t.waypoint_times(), 1, t.dt(),
                                                  std::move(shifted)),
               "min\\(k dt, duration\\)");
}

}  // namespace
}  // namespace telos::planners
