#pragma once

#include "telos/models/inference/estimator.hpp"

namespace telos::models {

/// Amnesic inference (Eq. 13, docs/model.md): `c(g) = max(0, 1 − θ^d(g)/D)`, reported normalised as
/// `s(g) = c(g)/Σc` (uniform when Σc = 0). It keeps no history.
class AmnesicEstimator final : public Estimator {
 public:
  /// @pre max_distance > 0 and finite (m).
  explicit AmnesicEstimator(double max_distance);

  [[nodiscard]] std::string_view name() const override { return "amnesic"; }
  [[nodiscard]] bool probabilistic() const override { return false; }
  void reset(std::size_t n_goals, EstimatorState* state) const override;
  void step(const StepFeatures& features, EstimatorState* state) const override;

 private:
  double max_distance_;
  // 1/D when D is a power of two (then θ/D and θ · (1/D) are the same double), else 0.
  double exact_inverse_ = 0.0;
};

}  // namespace telos::models
