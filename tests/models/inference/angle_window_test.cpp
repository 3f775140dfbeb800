#include "telos/models/inference/angle_window.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numbers>
#include <vector>

#include "models/inference/reference_rbii.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::models {
namespace {

// One `advance` is `evict`, `push` (with a sample) and `mean`: the same window, bit for bit the
// same means and the smallest of them, whether no sample, one or several leave, at idle steps,
// and when the ring must grow.
RC_GTEST_PROP(AngleWindow, AdvanceIsEvictPushAndMean, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 9);
  const auto capacity = *rc::gen::inRange<std::size_t>(1, 24);
  AngleWindow fast;
  AngleWindow slow;
  fast.reset(n, capacity);
  slow.reset(n, capacity);
  std::vector<double> fast_mean(n), slow_mean(n);
  for (const StepFeatures& f :
       testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 80))) {
    const std::span<const double> sample =
        f.action_valid ? std::span<const double>(f.angle) : std::span<const double>();
    double lowest = -1.0;
    const bool has = fast.advance(f.time_s, 2.0, sample, fast_mean, &lowest);
    slow.evict(f.time_s, 2.0);
    if (f.action_valid) slow.push(f.time_s, f.angle);
    RC_ASSERT(has == !slow.empty());
    RC_ASSERT(fast == slow);
    if (!has) continue;
    const double slow_lowest = slow.mean(slow_mean);
    RC_ASSERT(testing::same_bits(fast_mean, slow_mean));
    RC_ASSERT(lowest == slow_lowest);
    RC_ASSERT(lowest == *std::min_element(slow_mean.begin(), slow_mean.end()));
  }
}

TEST(AngleWindow, MeansTheSamplesOfTheLastWindow) {
  AngleWindow w;
  w.reset(2, 2);
  std::vector<double> m(2);
  w.evict(0.0, 1.0);
  w.push(0.0, std::vector<double>{1.0, 0.0});
  w.evict(0.5, 1.0);
  w.push(0.5, std::vector<double>{2.0, 3.0});
  w.mean(m);
  EXPECT_NEAR(m[0], 1.5, 1e-12);  // (1 + 2) / 2
  EXPECT_NEAR(m[1], 1.5, 1e-12);  // (0 + 3) / 2
  // At t = 1 the sample of t = 0 is exactly W old: outside (t − W, t].
  w.evict(1.0, 1.0);
  EXPECT_EQ(w.count(), 1u);
  w.push(1.0, std::vector<double>{3.0, 3.0});  // grows past the capacity of 2 as needed
  w.evict(1.2, 1.0);
  w.push(1.2, std::vector<double>{0.0, 0.0});
  EXPECT_EQ(w.count(), 3u);
  EXPECT_GE(w.capacity(), 3u);
  w.mean(m);
  EXPECT_NEAR(m[0], 5.0 / 3.0, 1e-12);  // (2 + 3 + 0) / 3
  w.evict(10.0, 1.0);
  EXPECT_TRUE(w.empty());
}

// docs/model.md: membership of (t − W, t] is decided with a tolerance of 1e-9 s. With step times
// t = tick · dt at exact multiples of the inference step, t − t_s for a sample W old rounds to
// either side of W; the window must still hold exactly W · rate samples once full.
TEST(AngleWindow, HoldsExactlyTwentySamplesAtTenHertzTicks) {
  AngleWindow w;
  w.reset(1, 22);
  const double dt = 0.01;  // kernel tick (s); inference every 10th tick
  for (std::int64_t i = 0; i < 20000; ++i) {
    const double t = static_cast<double>(10 * i) * dt;
    w.evict(t, 2.0);
    w.push(t, std::vector<double>{0.5});
    ASSERT_EQ(w.count(), static_cast<std::size_t>(std::min<std::int64_t>(i + 1, 20)))
        << "step " << i << " at t = " << t;
  }
  // The same at 18 Hz steps (t = k / 18): a window of 2 s holds 36 samples.
  w.reset(1, 40);
  for (std::int64_t k = 0; k < 20000; ++k) {
    const double t = static_cast<double>(k) / 18.0;
    w.evict(t, 2.0);
    w.push(t, std::vector<double>{0.5});
    ASSERT_EQ(w.count(), static_cast<std::size_t>(std::min<std::int64_t>(k + 1, 36)))
        << "step " << k;
  }
}

TEST(AngleWindow, BoundaryToleranceIsOneNanosecond) {
  AngleWindow w;
  w.reset(1, 4);
  w.push(0.0, std::vector<double>{1.0});
  w.evict(1.0 - 2e-9, 1.0);  // age W − 2e-9: still inside
  EXPECT_EQ(w.count(), 1u);
  w.evict(1.0 - 0.5e-9, 1.0);  // age within 1e-9 of W: has left
  EXPECT_EQ(w.count(), 0u);
}

TEST(AngleWindow, FixedPointSumsDoNotDrift) {
  AngleWindow w;
  w.reset(1, 8);
  std::vector<double> m(1);
  for (int i = 0; i < 100000; ++i) {
    const double t = 0.1 * i;
    w.evict(t, 0.45);
    w.push(t, std::vector<double>{(i % 7) * 0.1234567});
  }
  // The last five samples are i = 99995…99999, i mod 7 = 0, 1, 2, 3, 4.
  w.mean(m);
  EXPECT_EQ(w.count(), 5u);
  EXPECT_NEAR(m[0], 2.0 * 0.1234567, 1e-12);
}

TEST(StepFeatures, ActionAngleOnTheActiveSubspace) {
  Twist u = Twist::Zero();
  u << 1, 0, 0, 0, 0, 5;
  Twist r = Twist::Zero();
  r << 1, 1, 0, 3, 0, 0;
  // Translation mode: (1,0,0) vs (1,1,0): 45°.
  EXPECT_NEAR(action_angle(u, r, twist_mask(ControlMode::kTranslation)), std::numbers::pi / 4,
              1e-15);
  // Wrist mode: (0,0,5) vs (3,0,0): 90°.
  EXPECT_NEAR(action_angle(u, r, twist_mask(ControlMode::kWrist)), std::numbers::pi / 2, 1e-15);
  // A 1-D mode: same sign 0, opposite sign π.
  Twist r2 = Twist::Zero();
  r2[0] = -0.2;
  EXPECT_NEAR(action_angle(u, r2, twist_mask(ControlMode::kForwardBack)), std::numbers::pi, 1e-15);
  // u_r vanishing on the subspace: the uninformative π/2.
  EXPECT_EQ(action_angle(u, r2, twist_mask(ControlMode::kWristOrientation)), std::numbers::pi / 2);
}

TEST(StepFeatures, InvalidSamples) {
  std::vector<Goal> goals(1);
  goals[0].name = "a";
  goals[0].pose.position = Vec3(1, 0, 0);
  std::vector<Twist> ur = {Twist::Ones()};
  InferenceInput in;
  in.goals = goals;
  in.autonomy_twists = ur;
  in.user_twist = Twist::Zero();
  in.user_twist[3] = 1.0;  // rotation only
  StepFeatures f;
  in.mode = ControlMode::kTranslation;
  compute_step_features(in, ActionSubspace::kActiveMode, &f);
  EXPECT_FALSE(f.action_valid);  // nothing on the translation components
  EXPECT_EQ(f.distance[0], 1.0);
  compute_step_features(in, ActionSubspace::kFull, &f);
  EXPECT_TRUE(f.action_valid);  // the full twist is compared
  in.mode = ControlMode::kFinger;
  compute_step_features(in, ActionSubspace::kActiveMode, &f);
  EXPECT_FALSE(f.action_valid);
  in.mode = ControlMode::kWrist;
  in.user_twist_valid = false;
  compute_step_features(in, ActionSubspace::kActiveMode, &f);
  EXPECT_FALSE(f.action_valid);
  in.user_twist_valid = true;
  compute_step_features(in, ActionSubspace::kActiveMode, &f);
  EXPECT_TRUE(f.action_valid);
}

}  // namespace
}  // namespace telos::models
