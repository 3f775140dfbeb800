#include "telos/models/assist/blending.hpp"

#include "telos/core/check.hpp"

namespace telos::models {

double blend_alpha(double confidence, double delta1, double delta2, double delta3) {
  TELOS_CHECK(delta1 < delta2, "delta1 < delta2");
  if (!(confidence > delta1)) return 0.0;  // also for a NaN confidence: no assistance
  if (confidence > delta2) return delta3;
  return delta3 * ((confidence - delta1) / (delta2 - delta1));
}

double blend_alpha(double confidence, const InferenceConfig& config) {
  return blend_alpha(confidence, config.delta1, config.delta2, config.delta3);
}

Twist blend(const Twist& user, const Twist& autonomy, double alpha) {
  TELOS_CHECK(alpha >= 0.0 && alpha <= 1.0, "alpha in [0, 1]");
  return (1.0 - alpha) * user + alpha * autonomy;
}

}  // namespace telos::models
