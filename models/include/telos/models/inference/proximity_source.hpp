#pragma once

#include "telos/models/inference/observation_source.hpp"

namespace telos::models {

/// Proximity (docs/model.md): `log P(θ^d | g) = −κ θ^d(g)`, θ^d the end-effector-to-goal distance.
class ProximitySource final : public ObservationSource {
 public:
  /// @pre kappa >= 0 and finite (1/m).
  explicit ProximitySource(double kappa);

  [[nodiscard]] std::string_view name() const override { return "proximity"; }
  void reset(std::size_t n_goals, SourceState* state) const override;
  [[nodiscard]] bool log_likelihood(const StepFeatures& features, SourceState* state,
                                    std::span<double> out) const override;
  /// `−κ θ^d(g)` as the scaled term (−κ, θ^d) when every distance is finite (`kGeneral` else).
  [[nodiscard]] ScaledObservation observe_scaled(const StepFeatures& features, SourceState* state,
                                                 std::span<double> scratch,
                                                 ScaledTerm* term) const override;

 private:
  double kappa_;
};

}  // namespace telos::models
