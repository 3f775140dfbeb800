#include "telos/models/inference/progress_source.hpp"

#include <cmath>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos::models {

ProgressSource::ProgressSource(double progress_beta) : beta_(progress_beta) {
  TELOS_CHECK(std::isfinite(progress_beta) && progress_beta >= 0.0, "progress_beta >= 0");
}

void ProgressSource::reset(std::size_t /*n_goals*/, SourceState* /*state*/) const {}

bool ProgressSource::log_likelihood(const StepFeatures& features, SourceState* /*state*/,
                                    std::span<double> out) const {
  return values(features, beta_, out);
}

bool ProgressSource::values(const StepFeatures& features, double progress_beta,
                            std::span<double> out) {
  TELOS_CHECK(out.size() == features.size(), "one output per goal");
  if (!features.action_valid) return false;
  const double scale = progress_beta * features.action_norm;
  for (std::size_t g = 0; g < out.size(); ++g) {
    // π/2 (a vanished u_r) is exactly uninformative: cos rounds it to 6e-17, not 0.
    const double a = features.angle[g];
    out[g] = a == std::numbers::pi / 2.0 ? 0.0 : scale * std::cos(a);
  }
  return true;
}

}  // namespace telos::models
