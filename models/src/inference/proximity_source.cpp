#include "telos/models/inference/proximity_source.hpp"

#include <cmath>

#include "telos/core/check.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {

ProximitySource::ProximitySource(double kappa) : kappa_(kappa) {
  TELOS_CHECK(std::isfinite(kappa) && kappa >= 0.0, "kappa >= 0");
}

void ProximitySource::reset(std::size_t /*n_goals*/, SourceState* /*state*/) const {}

bool ProximitySource::log_likelihood(const StepFeatures& features, SourceState* /*state*/,
                                     std::span<double> out) const {
  TELOS_CHECK(out.size() == features.size(), "one output per goal");
  for (std::size_t g = 0; g < out.size(); ++g) out[g] = -kappa_ * features.distance[g];
  return true;
}

ScaledObservation ProximitySource::observe_scaled(const StepFeatures& features,
                                                  SourceState* /*state*/,
                                                  std::span<double> /*scratch*/,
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
