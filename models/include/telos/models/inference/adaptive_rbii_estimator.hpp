#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include "telos/models/inference/estimator.hpp"
#include "telos/models/inference/inference_config.hpp"

namespace telos::models {

/// RBII-2 with an online rationality index: a joint posterior over (goal, β) with β on a fixed
/// grid β_1 … β_K (`InferenceConfig::beta_grid`, default 16 log-spaced in [0.05, 20]).
/// * β is constant within a trial: its prior is uniform over the grid and it never jumps.
/// * Goals change as in RBII (Δ or the switch rate, docs/model.md), independently of β:
///   `P̄(g, k) = (1 − Δ) P(g, k) + Δ/(n−1) (P(k) − P(g, k))`.
/// * Evidence: proximity `−κ θ^d(g)` as in RBII-2, and the action's Boltzmann likelihood
///   with its normaliser, which does depend on β:
///   `log P(ā | g, β) = −β ā(g) − log Z_d(β)`, `Z_d(β) = ∫ e^{−βa} s_d(a) da` where
///   `s_d(a) ∝ sin^{d−2}(a)` is the angle density of a uniform direction among the d compared
///   twist components (d = 1: the angle is 0 or π, each with weight ½), in closed form.
/// * Idle steps (no action sample) as in RBII: the action term weighted by
///   `idle_action_weight`, the transition's clock at `idle_switch_scale` (InferenceConfig).
/// It reports the goal marginal `b(g) = Σ_k P(g, k)` and the posterior mean of β.
class AdaptiveRbiiEstimator final : public Estimator {
 public:
  /// @pre config validated.
  explicit AdaptiveRbiiEstimator(const InferenceConfig& config);

  [[nodiscard]] std::string_view name() const override { return "rbii-2-adaptive"; }
  void reset(std::size_t n_goals, EstimatorState* state) const override;
  void step(const StepFeatures& features, EstimatorState* state) const override;

  [[nodiscard]] const std::vector<double>& beta_grid() const { return beta_; }
  /// `log Z_d(β_k)` for the grid point k and d compared components (1–6).
  [[nodiscard]] double log_normaliser(std::size_t k, int dims) const;

 private:
  void add_evidence(const StepFeatures& features, EstimatorState* state) const;
  void predict(double delta, EstimatorState* state) const;

  InferenceConfig config_;
  std::vector<double> beta_;
  std::vector<std::array<double, 6>> log_z_;  // per grid point, d = 1 … 6
  std::size_t expected_samples_;
};

}  // namespace telos::models
