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

}  // namespace telos::models
