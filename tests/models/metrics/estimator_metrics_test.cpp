#include "telos/models/metrics/estimator_metrics.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <vector>

namespace telos::models {
namespace {

// Ten steps, true goal 0; MAP, confidence, b(y):
//  i: 0    1    2    3    4    5    6    7    8    9
//  g* 1    1    0    0    0    0    0    0    0    0
//  C  0.1  0.5  0.2  0.4  0.4  0.4  0.4  0.4  0.4  0.4
//  b  0.45 0.2  0.55 0.7  0.7  0.7  0.7  0.7  0.7  1.0
std::vector<StepRecord> records() {
  std::vector<StepRecord> r;
  const std::size_t map[] = {1, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  const double c[] = {0.1, 0.5, 0.2, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4, 0.4};
  const double b[] = {0.45, 0.2, 0.55, 0.7, 0.7, 0.7, 0.7, 0.7, 0.7, 1.0};
  for (int i = 0; i < 10; ++i) r.push_back({map[i], c[i], b[i], 0});
  return r;
}

TEST(EstimatorMetrics, PercentagesLogLossAndCurves) {
  const auto m = compute_metrics(records(), 0.3, true);
  EXPECT_EQ(m.steps, 10u);
  // Uncertain (C <= 0.3): steps 0 and 2. Incorrect-confident: step 1. Correct-confident: 3–9.
  EXPECT_DOUBLE_EQ(m.uncertain_pct, 20.0);
  EXPECT_DOUBLE_EQ(m.incorrect_confident_pct, 10.0);
  EXPECT_DOUBLE_EQ(m.correct_confident_pct, 70.0);
  // Log-loss: −(log 0.45 + log 0.2 + log 0.55 + 6 log 0.7 + log 1) / 10.
  const double ll = -(std::log(0.45) + std::log(0.2) + std::log(0.55) + 6 * std::log(0.7)) / 10.0;
  EXPECT_NEAR(*m.log_loss, ll, 1e-15);
  // Progress 0.1 holds step 0 only; 0.2 steps 0–1; 0.3 steps 0–2.
  EXPECT_DOUBLE_EQ(m.uncertain_curve[0], 100.0);
  EXPECT_DOUBLE_EQ(m.incorrect_confident_curve[1], 50.0);
  EXPECT_NEAR(m.uncertain_curve[2], 200.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.log_loss_curve[1], -(std::log(0.45) + std::log(0.2)) / 2, 1e-15);
  EXPECT_DOUBLE_EQ(m.correct_confident_curve[9], 70.0);
}

TEST(EstimatorMetrics, ShortTrialsAndNonProbabilistic) {
  // M = 3: progress of steps is 1/3, 2/3, 1. Prefix for p = 0.1 and 0.2 is empty: the first
  // step alone is used; p = 0.7 holds two steps.
  auto r = records();
  r.resize(3);
  const auto m = compute_metrics(r, 0.3, false);
  EXPECT_DOUBLE_EQ(m.uncertain_curve[0], 100.0);
  EXPECT_DOUBLE_EQ(m.uncertain_curve[1], 100.0);
  EXPECT_DOUBLE_EQ(m.uncertain_curve[6], 50.0);
  EXPECT_FALSE(m.log_loss);
  for (const auto& f : m.fields()) EXPECT_EQ(f.name.find("log_loss"), std::string::npos);
}

TEST(EstimatorMetrics, FieldsNameEveryValue) {
  const auto m = compute_metrics(records(), 0.3, true);
  const auto f = m.fields();
  ASSERT_EQ(f.size(), 5u + 4u * kProgressPoints);
  EXPECT_EQ(f[0].name, "steps");
  EXPECT_EQ(f[4].name, "log_loss");
  EXPECT_EQ(f[5].name, "correct_confident_pct_at_10");
  EXPECT_EQ(f.back().name, "log_loss_at_100");
  EXPECT_EQ(f.back().value, *m.log_loss);
}

TEST(StepLogLoss, ClampsAt1e15) {
  EXPECT_NEAR(step_log_loss(0.0), -std::log(1e-15), 1e-12);
  EXPECT_EQ(step_log_loss(1.0), 0.0);
  EXPECT_EQ(step_log_loss(1.0 + 1e-16), 0.0);
}

RC_GTEST_PROP(EstimatorMetrics, LogLossIsNonNegativeAndZeroOnlyForAPerfectBelief, ()) {
  const auto m = *rc::gen::inRange<std::size_t>(1, 50);
  std::vector<StepRecord> r(m);
  bool perfect = true;
  for (auto& s : r) {
    s.p_true = *rc::gen::weightedOneOf<double>(
        {{1, rc::gen::just(1.0)},
         {1, rc::gen::just(0.0)},
         {3, rc::gen::map(rc::gen::inRange(0, 1000001), [](int k) { return k / 1e6; })}});
    perfect = perfect && s.p_true == 1.0;
    s.confidence = 0.5;
  }
  const auto metrics = compute_metrics(r, 0.3, true);
  RC_ASSERT(*metrics.log_loss >= 0.0);
  RC_ASSERT((*metrics.log_loss == 0.0) == perfect);
  for (const double v : metrics.log_loss_curve) RC_ASSERT(v >= 0.0);
  RC_ASSERT(std::abs(metrics.correct_confident_pct + metrics.incorrect_confident_pct +
                     metrics.uncertain_pct - 100.0) < 1e-9);
}

}  // namespace
}  // namespace telos::models
