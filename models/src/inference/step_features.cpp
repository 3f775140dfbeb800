#include "telos/models/inference/step_features.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos::models {

void StepFeatures::resize(std::size_t n_goals) {
  distance.resize(n_goals);
  angle.resize(n_goals);
}

TwistMask compared_components(ControlMode mode, ActionSubspace subspace) {
  if (subspace == ActionSubspace::kFull) return {true, true, true, true, true, true};
  return twist_mask(mode);
}

namespace {

// Dot product and squared norms of u_h and u_r on the compared components.
struct Products {
  double dot = 0.0;
  double user_sq = 0.0;
  double autonomy_sq = 0.0;
};

Products masked_products(const Twist& u, const Twist& r, const TwistMask& mask) {
  Products p;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    p.dot += u[i] * r[i];
    p.user_sq += u[i] * u[i];
    p.autonomy_sq += r[i] * r[i];
  }
  return p;
}

}  // namespace

double action_angle(const Twist& user, const Twist& autonomy, const TwistMask& mask) {
  const Products p = masked_products(user, autonomy, mask);
  const double nu = std::sqrt(p.user_sq);
  const double nr = std::sqrt(p.autonomy_sq);
  TELOS_CHECK(nu > kTwistEpsilon, "action_angle needs a non-zero user command");
  if (!(nr > kTwistEpsilon)) return std::numbers::pi / 2.0;
  return std::acos(std::clamp(p.dot / (nu * nr), -1.0, 1.0));
}

void compute_step_features(const InferenceInput& input, ActionSubspace subspace,
                           StepFeatures* out) {
  const std::size_t n = input.goals.size();
  TELOS_CHECK(n >= 1 && input.autonomy_twists.size() == n, "one autonomy twist per goal");
  out->resize(n);
  out->time_s = input.time_s;
  out->position = input.end_effector.position;
  const Vec3 p = input.end_effector.position;
  for (std::size_t g = 0; g < n; ++g) {
    out->distance[g] = (p - input.goals[g].pose.position).norm();
  }
  const TwistMask mask = compared_components(input.mode, subspace);
  Twist keep;
  out->action_dims = 0;
  for (int i = 0; i < 6; ++i) {
    keep[i] = mask[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
    out->action_dims += mask[static_cast<std::size_t>(i)] ? 1 : 0;
  }
  // u_h restricted to the compared components; its dot product with any u_r then only sees them.
  const Twist user = input.user_twist.cwiseProduct(keep);
  const double nu = user.norm();
  out->action_valid = input.user_twist_valid && input.user_twist.allFinite() && nu > kTwistEpsilon;
  if (!out->action_valid) return;
  for (std::size_t g = 0; g < n; ++g) {
    const Twist r = input.autonomy_twists[g].cwiseProduct(keep);
    const double nr = r.norm();
    out->angle[g] = nr > kTwistEpsilon ? std::acos(std::clamp(user.dot(r) / (nu * nr), -1.0, 1.0))
                                       : std::numbers::pi / 2.0;
  }
}

}  // namespace telos::models
