#pragma once

#include <cmath>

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

// Inline: RBII-2's step calls it through a pointer to this final class, on its hot path.
[[gnu::always_inline]] inline ScaledObservation ProximitySource::observe_scaled(
    const StepFeatures& features, SourceState* /*state*/, std::span<double> /*scratch*/,
    ScaledTerm* term) const {
  const std::span<const double> d = features.distance;
  const double lowest = lowest_if_finite(d);
  const double scale = -kappa_;
  // A NaN or infinite distance (or −κ min θ^d overflowing) takes the general form, which
  // checks and handles −inf.
  if (!std::isfinite(lowest * scale)) return ScaledObservation::kGeneral;
  *term = ScaledTerm{d, lowest, scale};
  return ScaledObservation::kScaled;
}

}  // namespace telos::models
