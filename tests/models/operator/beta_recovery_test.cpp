// β recovery: fitting RBII-2's β (docs/model.md) on the simulated operator's runs. On the joystick
// β* grows strictly with the operator's β_true; on the Sip-N-Puff a 1-D command carries only a
// sign, so β* saturates once wrong signs become rare (1 / (1 + e^{2π}) = 0.0019 at β_true = 2).
// β* / β_true is not 1 (docs/operator.md says why); the tests print it. The same fit against the
// `correlated` and `submovement` operators, whose noise is not RBII-2's likelihood, prints the
// per-model table of docs/operator.md (β* against each model's own noise parameter, Spearman's ρ).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "models/operator/kinematic_harness.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

constexpr std::array<double, 5> kBetaTrue = {0.5, 1.0, 2.0, 4.0, 8.0};

// Runs `trials` closed-loop trials of an operator of `model` with profile `profile` whose
// parameter `key` is `value` and returns RBII-2's β*, with inference steps every 10 ticks (10 Hz
// at dt = 0.01 s) on the interface's u_h.
double fitted_beta(const ControlInterface& interface, OperatorModel model,
                   const OperatorParams& profile, const std::string& key, double value,
                   int trials) {
  SimulatedOperatorConfig config;
  config.params = profile;
  config.params.set(key, value, InputLocation("beta recovery"));
  config.model = model;
  config.goals = testing::scene_goals();
  IntentDrawOptions intent;
  // Training trajectories as in the paper's §3.5: each reaches one goal, no change of intent.
  intent.change_probability = 0.0;
  config.intent = intent;
  const SimulatedOperator op(config);
  const StraightLineProvider lines;
  const InferenceConfig inference;  // the defaults of docs/model.md: Δ = 0.1, κ = 2, W = 2 s
  BetaObjective objective(inference, config.goals.size());
  std::vector<Twist> autonomy(config.goals.size());
  StepFeatures features;
  features.resize(config.goals.size());
  for (int trial = 0; trial < trials; ++trial) {
    const auto rec = testing::run_trial(op, interface, lines, testing::scene_start(),
                                        static_cast<std::uint64_t>(trial), 3000);
    objective.begin_trajectory();
    testing::KinematicArm arm{testing::scene_start(), 0.0};
    for (std::size_t t = 0; t < rec.outputs.size(); ++t) {
      if (t % 10 == 0) {
        potential_field_twists(arm.pose, config.goals, {}, PotentialFieldConfig{}, autonomy);
        InferenceInput in;
        in.time_s = static_cast<double>(t) * 0.01;
        in.end_effector = arm.pose;
        in.user_twist = rec.outputs[t].twist;
        in.mode = rec.outputs[t].mode;
        in.autonomy_twists = autonomy;
        in.goals = config.goals;
        compute_step_features(in, inference.subspace, &features);
        objective.add_step(features, rec.labels[t]);
      }
      arm.integrate(rec.outputs[t], 0.01);
    }
  }
  // A range wider than the default [0, 20] (docs/model.md) so that no β* sits on the boundary.
  return fit_beta_grid(objective, 0.0, 40.0, 0.1).beta;
}

double fitted_beta(const ControlInterface& interface, double beta_true, int trials) {
  return fitted_beta(interface, OperatorModel::kBoltzmann, OperatorParams::novice(), "beta_true",
                     beta_true, trials);
}

std::vector<double> fitted_betas(const ControlInterface& interface, int trials) {
  std::vector<double> out;
  for (const double beta_true : kBetaTrue) {
    const double beta_star = fitted_beta(interface, beta_true, trials);
    std::printf("%s: beta_true %.1f -> beta* %.2f (ratio %.2f)\n",
                std::string(interface.device_name()).c_str(), beta_true, beta_star,
                beta_star / beta_true);
    out.push_back(beta_star);
  }
  return out;
}

TEST(BetaRecovery, FittedBetaGrowsStrictlyWithBetaTrueOnTheJoystick) {
  // 30 trials per β_true: with fewer, the objective's flat top at large β makes β* noisy.
  const auto beta_star = fitted_betas(JoystickInterface(), 30);
  for (std::size_t i = 1; i < beta_star.size(); ++i) {
    EXPECT_GT(beta_star[i], beta_star[i - 1]) << "beta_true " << kBetaTrue[i];
  }
}

TEST(BetaRecovery, FittedBetaOnTheSipNPuffRisesThenSaturates) {
  const auto beta_star = fitted_betas(SipNPuffInterface(), 20);
  EXPECT_GT(beta_star[2], beta_star[0]);  // β_true 2 vs 0.5: wrong signs 0.2 % vs 17 %
  for (const double b : beta_star) EXPECT_GT(b, 0.0);
  for (const double b : beta_star) EXPECT_LT(b, 40.0);
}

// Ranks (1-based, ties averaged) of `x`.
std::vector<double> ranks(const std::vector<double>& x) {
  std::vector<double> r(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double below = 0.0;
    double equal = 0.0;
    for (const double y : x) {
      below += y < x[i] ? 1.0 : 0.0;
      equal += y == x[i] ? 1.0 : 0.0;
    }
    r[i] = below + (equal + 1.0) / 2.0;
  }
  return r;
}

// Spearman's ρ: the Pearson correlation of the ranks.
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  const auto ra = ranks(a);
  const auto rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double mean = (n + 1.0) / 2.0;
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

TEST(BetaRecovery, SpearmanRhoByHand) {
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {10, 20, 30, 40}), 1.0);
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3, 4}, {4, 3, 2, 1}), -1.0);
  // Ranks (1, 2, 3) and (2, 1, 3): ρ = 1 − 6 · 2 / (3 · 8) = 0.5.
  EXPECT_DOUBLE_EQ(spearman({1, 2, 3}, {5, 4, 6}), 0.5);
}

// One operator model and its own noise parameter, from less to more rational, on top of a
// profile: `boltzmann` on the novice's, the two models calibrated to recorded people on the
// calibrated-gamepad profile (their fitted hesitation, letting go and rim pushes included).
struct NoiseAxis {
  OperatorModel model;
  OperatorParams profile;
  std::string key;
  std::array<double, 5> values;
};

const std::array<NoiseAxis, 3> kAxes = {{
    {OperatorModel::kBoltzmann, OperatorParams::novice(), "beta_true", {0.5, 1.0, 2.0, 4.0, 8.0}},
    {OperatorModel::kCorrelated,
     OperatorParams::calibrated_gamepad(),
     "direction_error_sd_rad",
     {1.6, 0.8, 0.4, 0.2, 0.1}},
    {OperatorModel::kSubmovement,
     OperatorParams::calibrated_gamepad(),
     "aim_noise_fraction",
     {0.4, 0.2, 0.1, 0.05, 0.025}},
}};

// β* of each level of `axis` (30 trials each) and Spearman's ρ between β* and the parameter,
// printed as a row of the docs' table.
std::vector<double> recovery_row(const ControlInterface& interface, const NoiseAxis& axis,
                                 double* rho) {
  std::vector<double> beta_star;
  std::string row = "| " + std::string(operator_model_name(axis.model)) + " | " +
                    std::string(interface.device_name()) + " | `" + axis.key + "` |";
  for (const double v : axis.values) {
    beta_star.push_back(fitted_beta(interface, axis.model, axis.profile, axis.key, v, 30));
    char cell[64];
    std::snprintf(cell, sizeof cell, " %g: %.1f |", v, beta_star.back());
    row += cell;
  }
  *rho = spearman(std::vector<double>(axis.values.begin(), axis.values.end()), beta_star);
  char cell[32];
  std::snprintf(cell, sizeof cell, " %.2f |", *rho);
  std::printf("%s%s\n", row.c_str(), cell);
  return beta_star;
}

TEST(BetaRecovery, PerModelTableOnTheJoystick) {
  // Fitting β ranks joystick operators under every model: β* rises with β_true and falls as the
  // correlated direction error or the submovement aim noise grows (ρ <= −0.7 leaves room for
  // the flat top where β* saturates for the least noisy levels; β* may reach the grid's top,
  // 40, when commands are all but exact).
  const std::array<double, 3> bound = {0.9, -0.7, -0.7};
  for (std::size_t i = 0; i < kAxes.size(); ++i) {
    double rho = 0.0;
    (void)recovery_row(JoystickInterface(), kAxes[i], &rho);
    if (bound[i] > 0.0) {
      EXPECT_GE(rho, bound[i]) << kAxes[i].key;
    } else {
      EXPECT_LE(rho, bound[i]) << kAxes[i].key;
    }
  }
}

TEST(BetaRecovery, PerModelTableOnTheSipNPuff) {
  // A 1-D command carries only a sign: boltzmann's β* saturates once wrong signs are rare (its
  // own test above), while the correlated and submovement noise still ranks operators.
  for (std::size_t i = 1; i < kAxes.size(); ++i) {
    double rho = 0.0;
    const auto beta_star = recovery_row(SipNPuffInterface(), kAxes[i], &rho);
    EXPECT_LE(rho, -0.7) << kAxes[i].key;
    for (const double b : beta_star) EXPECT_GE(b, 0.0) << kAxes[i].key;
  }
  double rho = 0.0;
  (void)recovery_row(SipNPuffInterface(), kAxes[0], &rho);
}

}  // namespace
}  // namespace telos::models
