// Switch rate (docs/model.md): Δ(Δt) = (n−1)/n · (1 − exp(−h·Δt·n/(n−1))), per step from its Δt.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/rbii_estimator.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {
namespace {

std::size_t gen_goals() { return *rc::gen::inRange<std::size_t>(2, 65); }
// A rate in [0, 20) Hz and a step in [0, 2) s, from integers so shrinking stays readable.
double gen_rate() { return *rc::gen::inRange(0, 20000) * 1e-3; }
double gen_step() { return *rc::gen::inRange(0, 20000) * 1e-4; }

// Two steps of Δt through Eq. 10 equal one step of 2Δt: the chain's semigroup property.
RC_GTEST_PROP(SwitchRate, TwoStepsComposeToOneOfTwiceTheLength, ()) {
  const std::size_t n = gen_goals();
  const double h = gen_rate();
  const double dt = gen_step();
  const Eigen::MatrixXd one = transition_matrix(n, switch_delta(h, dt, n));
  const Eigen::MatrixXd two = transition_matrix(n, switch_delta(h, 2.0 * dt, n));
  RC_ASSERT(((one * one) - two).cwiseAbs().maxCoeff() <= 1e-12);
}

RC_GTEST_PROP(SwitchRate, DeltaStaysInItsRangeAndGrowsWithTheStep, ()) {
  const std::size_t n = gen_goals();
  const double h = gen_rate();
  const double dt = gen_step();
  const double nd = static_cast<double>(n);
  const double d = switch_delta(h, dt, n);
  RC_ASSERT(d >= 0.0);
  RC_ASSERT(d <= (nd - 1.0) / nd);
  RC_ASSERT(d <= h * dt);  // 1 − e^−x <= x
  RC_ASSERT(switch_delta(h, dt + 0.01, n) >= d);
}

RC_GTEST_PROP(SwitchRate, SmallStepsGiveRateTimesStep, ()) {
  const std::size_t n = gen_goals();
  const double h = 0.001 + gen_rate();
  const double dt = *rc::gen::inRange(1, 1000) * 1e-9;
  const double d = switch_delta(h, dt, n);
  // Δ = hΔt (1 − x/2 + …) with x = hΔt n/(n−1) <= 4e-5.
  RC_ASSERT(std::abs(d / (h * dt) - 1.0) <= h * dt * 2.0);
}

TEST(SwitchRate, WorkedValues) {
  // n = 2, h = 1 Hz, Δt = 0.5 s: Δ = 1/2 (1 − e^−1) = 0.31606027941427883.
  EXPECT_NEAR(switch_delta(1.0, 0.5, 2), 0.5 * (1.0 - std::exp(-1.0)), 1e-16);
  EXPECT_EQ(switch_delta(3.0, 0.1, 1), 0.0);  // one goal: nowhere to go
  EXPECT_EQ(switch_delta(0.0, 0.1, 5), 0.0);
  // Very long steps make the prediction uniform: Δ → (n−1)/n.
  EXPECT_NEAR(switch_delta(10.0, 100.0, 4), 0.75, 1e-15);
}

// On irregular steps, the estimator uses each step's own Δt.
TEST(SwitchRate, EstimatorUsesEachStepsOwnInterval) {
  const std::vector<Goal> goals = testing::three_goals();
  InferenceConfig config;
  config.switch_rate_hz = 0.7;
  const RbiiEstimator rbii1 = make_rbii1(config);
  EstimatorState s;
  rbii1.reset(3, &s);
  Belief expected(3);
  std::vector<double> fused(3);
  std::vector<double> log_prior(3);
  models::log_prior(config, log_prior);
  const double times[] = {0.0, 0.05, 0.3, 0.31, 1.7};
  StepFeatures f;
  f.resize(3);
  for (std::size_t i = 0; i < 5; ++i) {
    f.time_s = times[i];
    f.position = Vec3(0.1 * static_cast<double>(i), 0.0, 0.0);
    for (std::size_t g = 0; g < 3; ++g) {
      f.distance[g] = (f.position - goals[g].pose.position).norm();
      fused[g] = -config.kappa * f.distance[g];
    }
    rbii1.step(f, &s);
    shift_to_zero_max(fused);
    const double delta = i == 0 ? 0.0 : switch_delta(0.7, times[i] - times[i - 1], 3);
    rbii_update(fused, delta, log_prior, i == 0, &expected);
    for (std::size_t g = 0; g < 3; ++g) {
      EXPECT_EQ(s.belief.probability(g), expected.probability(g)) << "step " << i;
    }
  }
}

TEST(SwitchRate, ConfigurationRejectsANegativeRate) {
  InferenceConfig config;
  config.switch_rate_hz = -0.1;
  const auto p = config.find_problem(2);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "inference.switch_rate_hz");
  EXPECT_EQ(p->message, "inference.switch_rate_hz: expected a finite rate >= 0 (Hz), got -0.1");
}

// An idle step runs the transition's clock at s: Δ(s·Δt) for a rate, s·Δ per step; a step
// with a command, or s = 1, is an ordinary step.
TEST(SwitchRate, IdleStepsRunTheClockAtTheIdleScale) {
  InferenceConfig c;
  c.switch_rate_hz = 0.8;
  c.idle_switch_scale = 0.25;
  EXPECT_EQ(c.step_delta(3, 0.2, true), switch_delta(0.8, 0.2, 3));
  EXPECT_EQ(c.step_delta(3, 0.2, false), switch_delta(0.8, 0.05, 3));
  c.idle_switch_scale = 0.0;
  EXPECT_EQ(c.step_delta(3, 0.2, false), 0.0);
  c.idle_switch_scale = 1.0;
  EXPECT_EQ(c.step_delta(3, 0.2, false), c.step_delta(3, 0.2, true));
  InferenceConfig per_step;
  per_step.idle_switch_scale = 0.25;
  EXPECT_EQ(per_step.step_delta(2, 0.1, true), 0.1);
  EXPECT_EQ(per_step.step_delta(2, 0.1, false), 0.025);
}

TEST(SwitchRate, ConfigurationRejectsIdleParametersOutsideTheUnitInterval) {
  InferenceConfig c;
  c.idle_action_weight = 1.5;
  auto p = c.find_problem(2);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->message, "inference.idle_action_weight: expected a value in [0, 1], got 1.5");
  c.idle_action_weight = 0.0;
  c.idle_switch_scale = -0.1;
  p = c.find_problem(2);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->key, "inference.idle_switch_scale");
}

}  // namespace
}  // namespace telos::models
