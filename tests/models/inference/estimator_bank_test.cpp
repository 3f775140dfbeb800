// The estimators as one family: a conformance property every estimator must meet, the
// change-of-intent behaviour of docs/model.md's baselines, and the bank's configuration checks.
#include "telos/models/inference/estimator_bank.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "models/inference/synthetic_log.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models {
namespace {

std::vector<Goal> three_goals() {
  std::vector<Goal> g(3);
  g[0].name = "A";
  g[0].pose.position = Vec3(0.4, 0.2, 0.0);
  g[1].name = "B";
  g[1].pose.position = Vec3(0.4, -0.3, 0.0);
  g[2].name = "C";
  g[2].pose.position = Vec3(0.2, 0.0, 0.3);
  return g;
}

// Every estimator, on random goals and random inputs (including no command, finger mode and
// an end effector sitting on a goal), keeps a valid belief, MAP and confidence.
RC_GTEST_PROP(EstimatorConformance, EveryEstimatorKeepsAValidBelief, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 17);
  RandomStream rng(*rc::gen::arbitrary<std::uint64_t>());
  std::vector<Goal> goals(n);
  for (std::size_t g = 0; g < n; ++g) {
    goals[g].name = "g" + std::to_string(g);
    goals[g].pose.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
  }
  InferenceConfig config;
  config.delta = n == 1 ? 0.0 : rng.uniform(0.0, 1.0) * (n - 1.0) / n;
  config.beta = rng.uniform(0.0, 20.0);
  config.memory_cost_scale = rng.uniform(0.0, 1000.0);
  config.subspace = rng.bernoulli(0.5) ? ActionSubspace::kFull : ActionSubspace::kActiveMode;
  config.idle_action_weight = rng.bernoulli(0.5) ? 1.0 : rng.uniform(0.0, 1.0);
  config.idle_switch_scale = rng.bernoulli(0.5) ? 1.0 : rng.uniform(0.0, 1.0);
  const EstimatorBank bank(config);
  BankState state = bank.make_state(n);
  std::vector<Twist> ur(n);
  const auto steps = *rc::gen::inRange(1, 40);
  for (int i = 0; i < steps; ++i) {
    InferenceInput in;
    in.time_s = 0.1 * i;
    in.end_effector.position =
        rng.bernoulli(0.1) ? goals[rng.below(n)].pose.position
                           : Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    for (int k = 0; k < 6; ++k) in.user_twist[k] = rng.bernoulli(0.2) ? 0.0 : rng.normal();
    in.user_twist_valid = rng.bernoulli(0.9);
    in.mode = static_cast<ControlMode>(rng.below(kControlModeCount));
    for (auto& u : ur) {
      for (int k = 0; k < 6; ++k) u[k] = rng.bernoulli(0.3) ? 0.0 : rng.normal();
    }
    in.autonomy_twists = ur;
    in.goals = goals;
    bank.step(in, &state);
    for (const EstimatorKind k : kAllEstimators) {
      const Belief& b = state.belief(k);
      double s = 0.0;
      for (const double p : b.probabilities()) {
        RC_ASSERT(std::isfinite(p) && p >= 0.0);
        s += p;
      }
      RC_ASSERT(std::abs(s - 1.0) <= 1e-12);
      RC_ASSERT(state.map(k) < n);
      RC_ASSERT(state.map(k) == b.map_index());
      RC_ASSERT(state.confidence(k) >= 0.0 && state.confidence(k) <= 1.0);
    }
    for (const double a : state.features.angle) {
      if (state.features.action_valid) RC_ASSERT(a >= 0.0 && a <= std::numbers::pi);
    }
  }
}

// The operator heads for A for 4 s, then for B (docs/model.md, "Baselines"; the paper's Fig. 6–7).
// Memory's score depends on progress from the start, |p_s − p_g| − |p_t − p_g|, and with
// λ = 100/m it stays sure of A until the end effector is nearer B than A; RBII-2 reads the
// commands, which now point at B, and recovers within about a second and a half.
TEST(ChangeOfIntent, Rbii2RecoversAndMemoryDoesNot) {
  const auto goals = three_goals();
  testing::SyntheticOptions o;
  o.steps = 60;
  o.first_goal = 0;
  o.second_goal = 1;
  o.change_step = 40;
  RandomStream rng(7);
  const auto rows = testing::synthetic_log(goals, o, rng);
  const EstimatorBank bank(InferenceConfig{});
  BankState state = bank.make_state(goals.size());
  std::vector<StepRecord> rbii2_after;
  std::vector<StepRecord> memory_after;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    bank.step(testing::input_of(rows[i], goals), &state);
    if (i == o.change_step - 1) {
      // Before the change both are right and confident.
      EXPECT_EQ(state.map(EstimatorKind::kMemory), 0u);
      EXPECT_EQ(state.map(EstimatorKind::kRbii2), 0u);
      EXPECT_GT(state.confidence(EstimatorKind::kRbii2), 0.3);
    }
    if (i >= o.change_step) {
      rbii2_after.push_back(StepRecord::of(state.belief(EstimatorKind::kRbii2), 1));
      memory_after.push_back(StepRecord::of(state.belief(EstimatorKind::kMemory), 1));
    }
  }
  // At the end of the log RBII-2 is confident in B; memory still says A.
  EXPECT_EQ(state.map(EstimatorKind::kRbii2), 1u);
  EXPECT_GT(state.confidence(EstimatorKind::kRbii2), 0.3);
  EXPECT_EQ(state.map(EstimatorKind::kMemory), 0u);
  const auto m2 = compute_metrics(rbii2_after, 0.3, true);
  const auto mm = compute_metrics(memory_after, 0.3, true);
  EXPECT_GT(m2.correct_confident_pct, 25.0);
  EXPECT_EQ(mm.correct_confident_pct, 0.0);
  EXPECT_GT(mm.incorrect_confident_pct, 90.0);
  EXPECT_LT(*m2.log_loss, *mm.log_loss);
}

TEST(EstimatorBank, NamesAndKinds) {
  const EstimatorBank bank(InferenceConfig{});
  for (const EstimatorKind k : kAllEstimators) {
    EXPECT_EQ(bank.estimator(k).name(), estimator_name(k));
    EXPECT_EQ(parse_estimator(estimator_name(k)), k);
  }
  EXPECT_FALSE(bank.estimator(EstimatorKind::kAmnesic).probabilistic());
  EXPECT_TRUE(bank.estimator(EstimatorKind::kRbii2).probabilistic());
  EXPECT_FALSE(parse_estimator("rbii-3"));
}

TEST(EstimatorBank, ResetReturnsToTheFirstStep) {
  const auto goals = three_goals();
  RandomStream rng(3);
  testing::SyntheticOptions o;
  o.steps = 10;
  const auto rows = testing::synthetic_log(goals, o, rng);
  const EstimatorBank bank(InferenceConfig{});
  BankState a = bank.make_state(3);
  for (const auto& r : rows) bank.step(testing::input_of(r, goals), &a);
  bank.reset(3, &a);
  BankState b = bank.make_state(3);
  EXPECT_EQ(a, b);
  bank.step(testing::input_of(rows[0], goals), &a);
  bank.step(testing::input_of(rows[0], goals), &b);
  EXPECT_EQ(a, b);
}

TEST(EstimatorBank, InvalidConfigurationThrowsWithTheKey) {
  InferenceConfig c;
  c.delta = 0.7;
  const EstimatorBank bank(c);  // 0.7 is fine for some goal counts
  try {
    (void)bank.make_state(2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "inference.delta: expected a value in [0, 0.5] for 2 goals, got 0.7");
  }
  EXPECT_NO_THROW((void)bank.make_state(4));
  c = InferenceConfig{};
  c.beta = -1.0;
  EXPECT_THROW(EstimatorBank{c}, InputError);
}

}  // namespace
}  // namespace telos::models
