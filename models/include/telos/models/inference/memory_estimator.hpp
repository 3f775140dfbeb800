#pragma once

#include "telos/models/inference/estimator.hpp"
#include "telos/models/inference/inference_config.hpp"

namespace telos::models {

/// Memory-based inference (Eq. 15, after Dragan & Srinivasa; docs/model.md): with path length L_t
/// from the first step's position p_s and cost λ·length,
/// `log score(g) = −λ (L_t + |p_t − p_g|) + λ |p_s − p_g| + log P(g)`, normalised. The term
/// −λ L_t is the same for every goal and cancels in the normalisation, so it is left out.
class MemoryEstimator final : public Estimator {
 public:
  /// Reads `memory_cost_scale` (λ, 1/m) and `prior`. @pre config validated.
  explicit MemoryEstimator(const InferenceConfig& config);

  [[nodiscard]] std::string_view name() const override { return "memory"; }
  void reset(std::size_t n_goals, EstimatorState* state) const override;
  void step(const StepFeatures& features, EstimatorState* state) const override;

 private:
  double cost_scale_;
  InferenceConfig config_;
};

}  // namespace telos::models
