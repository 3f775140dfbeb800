// β recovery: fitting RBII-2's β (docs/model.md) on the simulated operator's runs. On the joystick
// β* grows strictly with the operator's β_true; on the Sip-N-Puff a 1-D command carries only a
// sign, so β* saturates once wrong signs become rare (1 / (1 + e^{2π}) = 0.0019 at β_true = 2).
// β* / β_true is not 1 (docs/operator.md says why); the tests print it.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <vector>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

constexpr std::array<double, 5> kBetaTrue = {0.5, 1.0, 2.0, 4.0, 8.0};

// Runs `trials` closed-loop trials of an operator with `beta_true` and returns RBII-2's β*,
// with inference steps every 10 ticks (10 Hz at dt = 0.01 s) on the interface's u_h.
double fitted_beta(const ControlInterface& interface, double beta_true, int trials) {
  SimulatedOperatorConfig config;
  config.params = OperatorParams::novice();
  config.params.beta_true = beta_true;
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

}  // namespace
}  // namespace telos::models
