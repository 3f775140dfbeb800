// rbii-2-adaptive: the joint posterior over (goal, β) — shared estimator properties, the
// normaliser Z_d(β), and that its β posterior finds a known β.
#include "telos/models/inference/adaptive_rbii_estimator.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "models/inference/synthetic_log.hpp"
#include "telos/models/inference/estimator_bank.hpp"

namespace telos::models {
namespace {

struct RandomScene {
  std::vector<Goal> goals;
  std::vector<InferenceInput> inputs;
  std::vector<std::vector<Twist>> autonomy;  // owns what the inputs' spans view
};

// Random goals and random steps (no command, finger mode, irregular times included).
RandomScene random_scene(std::size_t n, int steps, RandomStream& rng) {
  RandomScene s;
  s.goals.resize(n);
  for (std::size_t g = 0; g < n; ++g) {
    s.goals[g].name = "g" + std::to_string(g);
    s.goals[g].pose.position = Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
  }
  s.autonomy.resize(static_cast<std::size_t>(steps), std::vector<Twist>(n));
  double t = 0.0;
  for (int i = 0; i < steps; ++i) {
    InferenceInput in;
    t += rng.uniform(0.02, 0.2);
    in.time_s = t;
    in.end_effector.position = Vec3(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    for (int k = 0; k < 6; ++k) in.user_twist[k] = rng.bernoulli(0.2) ? 0.0 : rng.normal();
    in.mode = static_cast<ControlMode>(rng.below(kControlModeCount));
    for (auto& u : s.autonomy[static_cast<std::size_t>(i)]) {
      for (int k = 0; k < 6; ++k) u[k] = rng.bernoulli(0.3) ? 0.0 : rng.normal();
    }
    s.inputs.push_back(in);
  }
  return s;
}

InferenceConfig random_config(std::size_t n, RandomStream& rng) {
  InferenceConfig c;
  c.delta = rng.uniform(0.0, 1.0) * (static_cast<double>(n) - 1.0) / static_cast<double>(n);
  if (rng.bernoulli(0.5)) c.switch_rate_hz = rng.uniform(0.0, 3.0);
  c.kappa = rng.uniform(0.0, 10.0);
  c.beta_grid_points = static_cast<double>(1 + rng.below(20));
  // Idle rows: the paper's reading (1), none (0), or in between.
  const auto idle = [&rng] {
    const auto k = rng.below(3);
    return k == 0 ? 1.0 : (k == 1 ? 0.0 : rng.uniform(0.0, 1.0));
  };
  c.idle_action_weight = idle();
  c.idle_switch_scale = idle();
  if (rng.bernoulli(0.5)) c.progress_beta = rng.uniform(0.0, 200.0);  // RBII-2's progress source
  return c;
}

// Relabelling the goals relabels every estimator's belief (the prior is uniform).
RC_GTEST_PROP(EstimatorConformance, PermutingGoalsPermutesEveryBelief, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 9);
  RandomStream rng(*rc::gen::arbitrary<std::uint64_t>());
  RandomScene scene = random_scene(n, *rc::gen::inRange(1, 30), rng);
  std::vector<std::size_t> perm(n);
  for (std::size_t i = 0; i < n; ++i) perm[i] = (i + 1) % n;  // goal i is listed at perm[i]
  RandomScene permuted = scene;
  for (std::size_t g = 0; g < n; ++g) permuted.goals[perm[g]] = scene.goals[g];
  const EstimatorBank bank(random_config(n, rng));
  BankState a = bank.make_state(n);
  BankState b = bank.make_state(n);
  for (std::size_t i = 0; i < scene.inputs.size(); ++i) {
    for (std::size_t g = 0; g < n; ++g) permuted.autonomy[i][perm[g]] = scene.autonomy[i][g];
    InferenceInput x = scene.inputs[i];
    x.goals = scene.goals;
    x.autonomy_twists = scene.autonomy[i];
    InferenceInput y = x;
    y.goals = permuted.goals;
    y.autonomy_twists = permuted.autonomy[i];
    bank.step(x, &a);
    bank.step(y, &b);
    for (const EstimatorKind k : kAllEstimators) {
      for (std::size_t g = 0; g < n; ++g) {
        RC_ASSERT(std::abs(a.belief(k).probability(g) - b.belief(k).probability(perm[g])) <= 1e-9);
      }
    }
    RC_ASSERT(std::abs(a[EstimatorKind::kRbii2Adaptive].beta_mean -
                       b[EstimatorKind::kRbii2Adaptive].beta_mean) <= 1e-9);
  }
}

// Adding a constant to every goal's proximity log-likelihood (every distance + c) changes
// nothing for the estimators built on RBII; and the adaptive one keeps a β mean in its grid.
RC_GTEST_PROP(EstimatorConformance, ConstantShiftOfTheProximitySourceChangesNothing, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 9);
  RandomStream rng(*rc::gen::arbitrary<std::uint64_t>());
  const InferenceConfig config = random_config(n, rng);
  const RbiiEstimator rbii1 = make_rbii1(config);
  const RbiiEstimator rbii2 = make_rbii2(config);
  const AdaptiveRbiiEstimator adaptive(config);
  const std::vector<const Estimator*> family = {&rbii1, &rbii2, &adaptive};
  const double c = rng.uniform(0.0, 5.0);
  const RandomScene scene = random_scene(n, *rc::gen::inRange(1, 30), rng);
  for (const Estimator* e : family) {
    EstimatorState a;
    EstimatorState b;
    e->reset(n, &a);
    e->reset(n, &b);
    StepFeatures f;
    for (std::size_t i = 0; i < scene.inputs.size(); ++i) {
      InferenceInput in = scene.inputs[i];
      in.goals = scene.goals;
      in.autonomy_twists = scene.autonomy[i];
      compute_step_features(in, config.subspace, &f);
      e->step(f, &a);
      for (double& d : f.distance) d += c;
      e->step(f, &b);
      for (std::size_t g = 0; g < n; ++g) {
        RC_ASSERT(std::abs(a.belief.probability(g) - b.belief.probability(g)) <= 1e-9);
      }
    }
    if (e == &adaptive) {
      RC_ASSERT(a.beta_mean >= config.beta_grid_min * (1 - 1e-12));
      RC_ASSERT(a.beta_mean <= config.beta_grid_max * (1 + 1e-12));
    }
  }
}

// Z_d(β) = ∫ e^(−βa) sin^(d−2) a da / ∫ sin^(d−2) a da, by Simpson's rule on 20000 intervals.
double simpson_normaliser(double beta, int dims) {
  constexpr int kIntervals = 20000;
  const double h = std::numbers::pi / kIntervals;
  double weighted = 0.0;
  double plain = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const double s = std::pow(std::sin(h * i), dims - 2);
    weighted += w * std::exp(-beta * h * i) * s;
    plain += w * s;
  }
  return weighted / plain;
}

TEST(AdaptiveRbii, GridAndNormaliserByHand) {
  InferenceConfig c;
  const AdaptiveRbiiEstimator e(c);
  ASSERT_EQ(e.beta_grid().size(), 16u);
  EXPECT_EQ(e.beta_grid().front(), 0.05);
  EXPECT_EQ(e.beta_grid().back(), 20.0);
  // Log-spaced: the ratio of neighbours is (20 / 0.05)^(1/15) = 400^(1/15).
  EXPECT_NEAR(e.beta_grid()[1] / e.beta_grid()[0], std::pow(400.0, 1.0 / 15.0), 1e-12);
  for (std::size_t k : {0u, 7u, 15u}) {
    const double b = e.beta_grid()[k];
    // d = 1: the angle is 0 or π, each with weight ½.
    EXPECT_NEAR(e.log_normaliser(k, 1), std::log(0.5 * (1 + std::exp(-b * std::numbers::pi))),
                1e-15);
    for (int d = 2; d <= 6; ++d) {
      EXPECT_NEAR(e.log_normaliser(k, d), std::log(simpson_normaliser(b, d)), 1e-9)
          << "beta " << b << " d " << d;
    }
  }
}

// On synthetic logs of an operator with a known β (commands Boltzmann-rational about the
// straight line to the goal, in translation mode), the β posterior gathers near that β.
TEST(AdaptiveRbii, BetaPosteriorConcentratesNearTheOperatorsBeta) {
  const auto goals = testing::three_goals();
  for (const double beta_true : {1.0, 4.0, 12.0}) {
    InferenceConfig c;
    const AdaptiveRbiiEstimator e(c);
    RandomStream rng(91);
    testing::SyntheticOptions o;
    o.steps = 400;
    o.dt = 0.1;
    o.speed = 0.01;  // slow, so the end effector stays far from the goals' repulsion
    o.beta_true = beta_true;
    o.start = Vec3(-0.3, 0.0, 0.0);
    EstimatorState s;
    e.reset(goals.size(), &s);
    StepFeatures f;
    for (const auto& r : testing::synthetic_log(goals, o, rng)) {
      compute_step_features(testing::input_of(r, goals), c.subspace, &f);
      e.step(f, &s);
    }
    EXPECT_NEAR(std::log(s.beta_mean), std::log(beta_true), std::log(1.5))
        << "beta_true " << beta_true << " posterior mean " << s.beta_mean;
    // Most of the mass lies on the grid points within a factor 2 of β_true.
    double near = 0.0;
    for (std::size_t k = 0; k < e.beta_grid().size(); ++k) {
      const double ratio = e.beta_grid()[k] / beta_true;
      if (ratio > 0.5 && ratio < 2.0) near += std::exp(s.beta_mass[k]);
    }
    EXPECT_GT(near, 0.9) << "beta_true " << beta_true;
    // At β = 1 the commands are nearly random and say little about the goal.
    if (beta_true >= 4.0) {
      EXPECT_EQ(s.map, 0u) << "beta_true " << beta_true;
    }
  }
}

TEST(AdaptiveRbii, OnePointGridIsRbii2WithThatBeta) {
  // With a single β the joint is RBII-2's belief: the normaliser is a constant and cancels.
  const auto goals = testing::three_goals();
  InferenceConfig c;
  c.beta_grid_points = 1;
  c.beta_grid_min = 2.5;
  c.beta = 2.5;
  c.switch_rate_hz = 0.4;
  c.idle_action_weight = 0.3;  // the options for idle rows act alike in both
  c.idle_switch_scale = 0.5;
  const AdaptiveRbiiEstimator adaptive(c);
  const RbiiEstimator rbii2 = make_rbii2(c);
  EstimatorState a;
  EstimatorState b;
  adaptive.reset(3, &a);
  rbii2.reset(3, &b);
  RandomStream rng(5);
  testing::SyntheticOptions o;
  o.beta_true = 2.0;
  o.change_step = 30;
  o.second_goal = 1;
  o.idle_every = 4;
  StepFeatures f;
  for (const auto& r : testing::synthetic_log(goals, o, rng)) {
    compute_step_features(testing::input_of(r, goals), c.subspace, &f);
    adaptive.step(f, &a);
    rbii2.step(f, &b);
    for (std::size_t g = 0; g < 3; ++g) {
      EXPECT_NEAR(a.belief.probability(g), b.belief.probability(g), 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(a.beta_mean, 2.5);  // Σ_k P(k) β_k with one k, P(k) = 1 up to rounding
}

}  // namespace
}  // namespace telos::models
