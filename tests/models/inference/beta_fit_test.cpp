#include "telos/models/inference/beta_fit.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>

#include "models/inference/reference_rbii.hpp"
#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models {
namespace {

std::vector<Goal> goals() { return testing::three_goals(); }

// A few labelled trajectories of an operator with β_true = 3, one with a change of intent.
std::vector<std::vector<testing::SyntheticRow>> logs() {
  const auto g = goals();
  RandomStream rng(2026);
  std::vector<std::vector<testing::SyntheticRow>> out;
  for (std::size_t k = 0; k < 6; ++k) {
    testing::SyntheticOptions o;
    o.steps = 50;
    o.beta_true = 3.0;
    o.first_goal = k % 3;
    o.second_goal = (k + 1) % 3;
    o.change_step = k == 5 ? 25 : 0;
    out.push_back(testing::synthetic_log(g, o, rng));
  }
  return out;
}

BetaObjective objective(const InferenceConfig& config) {
  const auto g = goals();
  BetaObjective obj(config, g.size());
  StepFeatures f;
  for (const auto& log : logs()) {
    obj.begin_trajectory();
    for (const auto& r : log) {
      compute_step_features(testing::input_of(r, g), config.subspace, &f);
      obj.add_step(f, r.true_goal);
    }
  }
  return obj;
}

TEST(BetaObjective, EqualsTheRbii2EstimatorsMeanLogLoss) {
  const InferenceConfig config;
  const BetaObjective obj = objective(config);
  EXPECT_EQ(obj.trajectory_count(), 6u);
  EXPECT_EQ(obj.step_count(), 300u);
  for (const double beta : {0.0, 1.0, 4.5}) {
    InferenceConfig c = config;
    c.beta = beta;
    const RbiiEstimator rbii2 = make_rbii2(c);
    const auto g = goals();
    double total = 0.0;
    StepFeatures f;
    for (const auto& log : logs()) {
      EstimatorState s;
      rbii2.reset(g.size(), &s);
      std::vector<StepRecord> records;
      for (const auto& r : log) {
        compute_step_features(testing::input_of(r, g), c.subspace, &f);
        rbii2.step(f, &s);
        records.push_back(StepRecord::of(s.belief, r.true_goal));
      }
      total += *compute_metrics(records, c.delta1, true).log_loss;
    }
    EXPECT_EQ(obj.mean_log_loss(beta), total / 6.0) << "beta " << beta;
  }
}

// The objective, which caches everything but β's arithmetic, gives bit for bit the mean
// log-loss of RBII-2 fused and updated step by step, on random logs (irregular times, idle
// steps, an emptied window) and random β, κ, Δ and idle weight.
RC_GTEST_PROP(BetaObjective, EqualsTheStepByStepRbii2BitForBit, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 7);
  InferenceConfig config;
  config.kappa = *rc::gen::element(0.0, 2.0, 37.5);
  config.idle_action_weight = *rc::gen::element(0.0, 0.5, 1.0);
  config.delta = *rc::gen::element(0.0, 0.2, 1.0) * (n - 1.0) / n;
  BetaObjective objective(config, n);
  std::vector<std::vector<StepFeatures>> features;
  std::vector<std::vector<std::size_t>> labels;
  const auto logs = *rc::gen::inRange<std::size_t>(1, 4);
  for (std::size_t k = 0; k < logs; ++k) {
    features.push_back(testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 50)));
    labels.emplace_back();
    objective.begin_trajectory();
    for (const StepFeatures& f : features.back()) {
      labels.back().push_back(*rc::gen::inRange<std::size_t>(0, n));
      objective.add_step(f, labels.back().back());
    }
  }
  for (const double beta : {0.0, *rc::gen::inRange(0, 20001) / 1000.0}) {
    InferenceConfig c = config;
    c.beta = beta;
    const double expected = testing::reference_mean_log_loss(c, n, features, labels);
    RC_ASSERT(std::bit_cast<std::uint64_t>(objective.mean_log_loss(beta)) ==
              std::bit_cast<std::uint64_t>(expected));
  }
}

TEST(BetaFit, AnnealingLandsWithinOneGridStepOfADenseGrid) {
  const BetaObjective obj = objective(InferenceConfig{});
  const double step = 0.05;
  const BetaFitResult grid = fit_beta_grid(obj, 0.0, 20.0, step);
  EXPECT_EQ(grid.evaluations, 401);
  RandomStream rng(11);
  const BetaFitResult sa = fit_beta_annealing(obj, AnnealingOptions{}, rng);
  EXPECT_NEAR(sa.beta, grid.beta, step) << "grid " << grid.beta << " sa " << sa.beta;
  EXPECT_LE(sa.mean_log_loss, grid.mean_log_loss + 1e-4);
  // The data favour an informative β over β = 0 (action ignored).
  EXPECT_GT(grid.beta, 0.5);
  EXPECT_LT(grid.mean_log_loss, obj.mean_log_loss(0.0));
}

// Logs drawn from RBII-2's own observation model: the command direction is Boltzmann-rational
// about u_r(true goal) with density ∝ exp(−β_true a) (follow_field), the window holds one step
// (ā is that step's angle), κ = 0 (no proximity term, which the operator does not follow) and
// Δ = 0 (the intent never changes). The belief is then the exact posterior at β = β_true, so the
// mean log-loss is minimised near β_true: 300 logs × 20 steps from the origin, seed 9.
BetaObjective own_model_objective(double beta_true, InferenceConfig* config) {
  config->window_s = 1.0 / config->rate_hz;
  config->kappa = 0.0;
  config->delta = 0.0;
  const auto g = goals();
  BetaObjective obj(*config, g.size());
  RandomStream rng(9);
  StepFeatures f;
  for (std::size_t k = 0; k < 300; ++k) {
    testing::SyntheticOptions o;
    o.steps = 20;
    o.speed = 0.05;
    o.beta_true = beta_true;
    o.first_goal = k % 3;
    o.follow_field = true;
    obj.begin_trajectory();
    for (const auto& r : testing::synthetic_log(g, o, rng)) {
      compute_step_features(testing::input_of(r, g), config->subspace, &f);
      obj.add_step(f, r.true_goal);
    }
  }
  return obj;
}

TEST(BetaFit, RecoversTheBetaOfLogsDrawnFromItsOwnObservationModel) {
  for (const double beta_true : {0.5, 3.0, 10.0}) {
    InferenceConfig config;
    const BetaObjective obj = own_model_objective(beta_true, &config);
    RandomStream rng(1);
    const BetaFitResult sa = fit_beta_annealing(obj, AnnealingOptions{}, rng);
    EXPECT_GT(sa.beta, beta_true / 1.25) << "beta_true " << beta_true;
    EXPECT_LT(sa.beta, beta_true * 1.25) << "beta_true " << beta_true;
    // The annealing finds the objective's minimum on a fine grid.
    const BetaFitResult grid = fit_beta_grid(obj, 0.0, 20.0, 0.02);
    EXPECT_NEAR(sa.beta, grid.beta, 0.05) << "beta_true " << beta_true;
    EXPECT_LE(sa.mean_log_loss, grid.mean_log_loss + 1e-6) << "beta_true " << beta_true;
  }
}

TEST(BetaFit, SameSeedSameResult) {
  const BetaObjective obj = objective(InferenceConfig{});
  AnnealingOptions o;
  o.iterations = 40;
  RandomStream a(5);
  RandomStream b(5);
  const auto ra = fit_beta_annealing(obj, o, a);
  const auto rb = fit_beta_annealing(obj, o, b);
  EXPECT_EQ(ra.beta, rb.beta);
  EXPECT_EQ(ra.mean_log_loss, rb.mean_log_loss);
  EXPECT_EQ(ra.evaluations, 41);
}

}  // namespace
}  // namespace telos::models
