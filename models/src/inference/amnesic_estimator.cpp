#include "telos/models/inference/amnesic_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

AmnesicEstimator::AmnesicEstimator(double max_distance) : max_distance_(max_distance) {
  TELOS_CHECK(std::isfinite(max_distance) && max_distance > 0.0, "max_distance > 0");
  int exponent = 0;
  // A power of two whose reciprocal is a normal double: dividing by it and multiplying by its
  // reciprocal both scale exactly, so they round the same.
  if (std::frexp(max_distance, &exponent) == 0.5 && std::isnormal(1.0 / max_distance)) {
    exact_inverse_ = 1.0 / max_distance;
  }
}

void AmnesicEstimator::reset(std::size_t n_goals, EstimatorState* state) const {
  state->belief.resize(n_goals);
  state->fused.assign(n_goals, 0.0);
  state->record_decision();
  state->started = false;
}

void AmnesicEstimator::step(const StepFeatures& features, EstimatorState* state) const {
  const std::size_t n = features.size();
  TELOS_CHECK(state->belief.size() == n && state->fused.size() == n, "state sized for the goals");
  if (exact_inverse_ > 0.0) {  // the default D = 1 m: no division per goal
    for (std::size_t g = 0; g < n; ++g) {
      state->fused[g] = std::max(0.0, 1.0 - features.distance[g] * exact_inverse_);
    }
  } else {
    for (std::size_t g = 0; g < n; ++g) {
      state->fused[g] = std::max(0.0, 1.0 - features.distance[g] / max_distance_);
    }
  }
  state->belief.assign_weights(state->fused);
  state->record_decision();
  state->started = true;
}

}  // namespace telos::models
