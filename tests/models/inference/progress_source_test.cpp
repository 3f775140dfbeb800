// RBII-2's progress likelihood (docs/model.md, "Progress"): log P(u_h | g) = β_p |u_h| cos a(g),
// counted once per commanded step; off (no source) at β_p = 0.
#include "telos/models/inference/progress_source.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/parameter_fit.hpp"
#include "telos/models/inference/rbii_estimator.hpp"

namespace telos::models {
namespace {

// Two goals 1 m from the origin along x and y: their autonomy commands point straight at them.
std::vector<Goal> two_axis_goals() {
  std::vector<Goal> g(2);
  g[0].name = "A";
  g[0].pose.position = Vec3(1.0, 0.0, 0.0);
  g[1].name = "B";
  g[1].pose.position = Vec3(0.0, 1.0, 0.0);
  return g;
}

StepFeatures features_at(double t, const Vec3& u, const std::vector<Goal>& goals) {
  InferenceInput in;
  in.time_s = t;
  in.end_effector.position = Vec3::Zero();
  in.user_twist.head<3>() = u;
  in.mode = ControlMode::kTranslation;
  std::vector<Twist> u_r(goals.size(), Twist::Zero());
  for (std::size_t g = 0; g < goals.size(); ++g) u_r[g].head<3>() = goals[g].pose.position;
  in.autonomy_twists = u_r;
  in.goals = goals;
  StepFeatures f;
  compute_step_features(in, ActionSubspace::kActiveMode, &f);
  return f;
}

TEST(ProgressSource, LikelihoodIsBetaTimesSpeedTimesCosine) {
  const auto goals = two_axis_goals();
  // u_h = (0.06, 0.08, 0) m/s: |u_h| = 0.1, cos a(A) = 0.6, cos a(B) = 0.8, so the closing
  // rates are 0.06 and 0.08 m/s; at β_p = 50 s/m the log-likelihoods are 3 and 4.
  const StepFeatures f = features_at(0.0, Vec3(0.06, 0.08, 0.0), goals);
  EXPECT_NEAR(f.action_norm, 0.1, 1e-15);
  const ProgressSource source(50.0);
  SourceState state;
  source.reset(2, &state);
  std::vector<double> out(2);
  ASSERT_TRUE(source.log_likelihood(f, &state, out));
  EXPECT_NEAR(out[0], 3.0, 1e-12);
  EXPECT_NEAR(out[1], 4.0, 1e-12);
  // An idle step has no observation; a goal whose u_r vanishes gets exactly 0.
  EXPECT_FALSE(source.log_likelihood(features_at(0.1, Vec3::Zero(), goals), &state, out));
  StepFeatures at_goal = f;
  at_goal.angle[1] = std::numbers::pi / 2.0;
  ASSERT_TRUE(source.log_likelihood(at_goal, &state, out));
  EXPECT_EQ(out[1], 0.0);
}

// The worked example of docs/model.md: β = κ = 0, β_p = 50 s/m, Δ = 0.1 per step; a commanded
// step, an idle one, a commanded one.
TEST(ProgressSource, WorkedExampleThroughRbii2) {
  const auto goals = two_axis_goals();
  InferenceConfig config;
  config.beta = 0.0;
  config.kappa = 0.0;
  config.progress_beta = 50.0;
  const RbiiEstimator rbii2 = make_rbii2(config);
  EstimatorState s;
  rbii2.reset(2, &s);
  const Vec3 u(0.06, 0.08, 0.0);
  // Step 1 (no transition): b(A) = e^3 / (e^3 + e^4) = 1 / (1 + e) = 0.2689414213699951.
  rbii2.step(features_at(0.0, u, goals), &s);
  EXPECT_NEAR(s.belief.probability(0), 1.0 / (1.0 + std::exp(1.0)), 1e-12);
  // Step 2, idle: only the transition, b̄(A) = 0.8 b(A) + 0.1 = 0.3151531370959961.
  rbii2.step(features_at(0.1, Vec3::Zero(), goals), &s);
  const double b2 = 0.8 / (1.0 + std::exp(1.0)) + 0.1;
  EXPECT_NEAR(s.belief.probability(0), b2, 1e-12);
  // Step 3: b̄(A) = 0.8 b2 + 0.1 = 0.3521225096767969, then odds × e^(3 − 4):
  // b(A) = b̄ / (b̄ + (1 − b̄) e) = 0.1666271490263363.
  rbii2.step(features_at(0.2, u, goals), &s);
  const double bbar = 0.8 * b2 + 0.1;
  EXPECT_NEAR(s.belief.probability(0), bbar / (bbar + (1.0 - bbar) * std::exp(1.0)), 1e-12);
  EXPECT_NEAR(s.belief.probability(0), 0.1666271490263363, 1e-12);
}

// Random scene: commands of random direction and speed (idle steps included) at random times.
std::vector<StepFeatures> random_features(std::size_t n, int steps, RandomStream& rng,
                                          std::vector<Goal>* goals) {
  goals->resize(n);
  for (std::size_t g = 0; g < n; ++g) {
    (*goals)[g].name = "g" + std::to_string(g);
    (*goals)[g].pose.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
  }
  std::vector<StepFeatures> out;
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    t += rng.uniform(0.02, 0.2);
    InferenceInput in;
    in.time_s = t;
    in.end_effector.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
    if (!rng.bernoulli(0.3)) {
      in.user_twist.head<3>() = Vec3(rng.normal(), rng.normal(), rng.normal()) * 0.1;
    }
    in.mode = ControlMode::kTranslation;
    std::vector<Twist> u_r(n);
    potential_field_twists(in.end_effector, *goals, {}, PotentialFieldConfig{}, u_r);
    in.autonomy_twists = u_r;
    in.goals = *goals;
    StepFeatures f;
    compute_step_features(in, ActionSubspace::kActiveMode, &f);
    out.push_back(f);
  }
  return out;
}

RC_GTEST_PROP(ProgressSource, BeliefsStayFiniteAndNormalised, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 12);
  RandomStream rng(*rc::gen::arbitrary<std::uint64_t>());
  std::vector<Goal> goals;
  const auto steps = random_features(n, *rc::gen::inRange(1, 60), rng, &goals);
  InferenceConfig config;
  config.progress_beta = *rc::gen::inRange(0, 100000) * 1e-2;  // up to 1000 s/m
  if (rng.bernoulli(0.5)) config.switch_rate_hz = rng.uniform(0.0, 3.0);
  config.idle_switch_scale = rng.bernoulli(0.5) ? 0.0 : 1.0;
  const RbiiEstimator rbii2 = make_rbii2(config);
  EstimatorState s;
  rbii2.reset(n, &s);
  for (const StepFeatures& f : steps) {
    rbii2.step(f, &s);
    double total = 0.0;
    for (std::size_t g = 0; g < n; ++g) {
      const double p = s.belief.probability(g);
      RC_ASSERT(std::isfinite(p));
      RC_ASSERT(p >= 0.0);
      total += p;
    }
    RC_ASSERT(std::abs(total - 1.0) <= 1e-12);
  }
}

// A faster command in the same direction is stronger evidence: the log-odds between two goals
// move by β_p |u_h| (cos a(g) − cos a(h)), linear in the speed.
RC_GTEST_PROP(ProgressSource, LogOddsAreLinearInSpeed, ()) {
  const auto goals = two_axis_goals();
  const double angle = *rc::gen::inRange(0, 1000) * (std::numbers::pi / 2.0 / 1000.0);
  const double speed = *rc::gen::inRange(1, 1000) * 1e-4;
  const double beta_p = *rc::gen::inRange(1, 1000) * 0.5;
  const Vec3 dir(std::cos(angle), std::sin(angle), 0.0);
  InferenceConfig config;
  config.beta = 0.0;
  config.kappa = 0.0;
  config.progress_beta = beta_p;
  const RbiiEstimator rbii2 = make_rbii2(config);
  const auto log_odds = [&](double v) {
    EstimatorState s;
    rbii2.reset(2, &s);
    rbii2.step(features_at(0.0, dir * v, goals), &s);
    return s.belief.log_values()[0] - s.belief.log_values()[1];
  };
  const double expected = beta_p * speed * (std::cos(angle) - std::sin(angle));
  RC_ASSERT(std::abs(log_odds(speed) - expected) <= 1e-9 * (1.0 + std::abs(expected)));
  RC_ASSERT(std::abs(log_odds(2.0 * speed) - 2.0 * expected) <= 1e-9 * (1.0 + std::abs(expected)));
}

// β_p = 0 adds no source: RBII-2 is bit for bit the paper's.
TEST(ProgressSource, ZeroBetaIsThePapersRbii2BitForBit) {
  RandomStream rng(7);
  std::vector<Goal> goals;
  const auto steps = random_features(3, 80, rng, &goals);
  InferenceConfig with;
  with.progress_beta = 0.0;
  const RbiiEstimator a = make_rbii2(InferenceConfig{});
  const RbiiEstimator b = make_rbii2(with);
  EstimatorState sa;
  EstimatorState sb;
  a.reset(3, &sa);
  b.reset(3, &sb);
  ASSERT_EQ(sa.sources.size(), 2U);
  for (const StepFeatures& f : steps) {
    a.step(f, &sa);
    b.step(f, &sb);
    for (std::size_t g = 0; g < 3; ++g) {
      EXPECT_EQ(sa.belief.log_values()[g], sb.belief.log_values()[g]);
    }
  }
  with.progress_beta = 10.0;
  EstimatorState sc;
  make_rbii2(with).reset(3, &sc);
  EXPECT_EQ(sc.sources.size(), 3U);
}

// A fit of β_p on logs of a Boltzmann-rational operator (every third step idle) moves it well
// above 0 and lowers the held-out loss below that of RBII-2 without progress (β = κ = 0).
TEST(ProgressSource, FitOfProgressBetaUsesTheBanksRbii2) {
  const std::vector<Goal> goals = testing::three_goals();
  InferenceConfig base;
  base.beta = 0.0;
  base.kappa = 0.0;
  base.switch_rate_hz = 0.1;
  LogLossObjective objective(base, 3);
  RandomStream rng(3);
  for (std::size_t k = 0; k < 6; ++k) {
    testing::SyntheticOptions o;
    o.steps = 40;
    o.beta_true = 8.0;
    o.first_goal = k % 3;
    o.idle_every = 3;
    const auto rows = testing::synthetic_log(goals, o, rng);
    std::vector<StepFeatures> f(rows.size());
    std::vector<std::size_t> y;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      compute_step_features(testing::input_of(rows[i], goals), base.subspace, &f[i]);
      y.push_back(rows[i].true_goal);
    }
    objective.add_log(f, y);
  }
  InferenceConfig c = base;
  c.progress_beta = 40.0;
  const std::vector<std::size_t> all = {0, 1, 2, 3, 4, 5};
  const double loss = objective.mean_log_loss(c, all);
  EXPECT_LT(loss, objective.mean_log_loss(base, all));
  CrossValidationOptions options;
  options.keys = {"progress_beta"};
  options.folds = 3;
  const CrossValidatedFit fit = fit_parameters_cv(objective, options);
  EXPECT_GT(fit.fit.values[0], 10.0);
  EXPECT_LT(fit.mean_held_out_loss, fit.mean_held_out_loss_at_base);
}

}  // namespace
}  // namespace telos::models
