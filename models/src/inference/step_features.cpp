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

// 1 on the compared components, 0 elsewhere: u ⊙ keep restricts a twist to them.
Twist keep_vector(const TwistMask& mask) {
  Twist keep;
  for (int i = 0; i < 6; ++i) keep[i] = mask[static_cast<std::size_t>(i)] ? 1.0 : 0.0;
  return keep;
}

// The action angle (docs/model.md) of `user` (already restricted, norm `nu` > kTwistEpsilon) and
// `autonomy` (already restricted): π/2 when the autonomy command vanishes.
double restricted_angle(const Twist& user, double nu, const Twist& autonomy) {
  const double nr = autonomy.norm();
  return nr > kTwistEpsilon ? std::acos(std::clamp(user.dot(autonomy) / (nu * nr), -1.0, 1.0))
                            : std::numbers::pi / 2.0;
}

}  // namespace

double action_angle(const Twist& user, const Twist& autonomy, const TwistMask& mask) {
  const Twist keep = keep_vector(mask);
  const Twist u = user.cwiseProduct(keep);
  const double nu = u.norm();
  TELOS_CHECK(nu > kTwistEpsilon, "action_angle needs a non-zero user command");
  return restricted_angle(u, nu, autonomy.cwiseProduct(keep));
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
  const Twist keep = keep_vector(mask);
  out->action_dims = static_cast<int>(std::count(mask.begin(), mask.end(), true));
  // u_h restricted to the compared components; its dot product with any u_r then only sees them.
  const Twist user = input.user_twist.cwiseProduct(keep);
  const double nu = user.norm();
  out->action_valid = input.user_twist_valid && input.user_twist.allFinite() && nu > kTwistEpsilon;
  out->action_norm = out->action_valid ? nu : 0.0;
  if (!out->action_valid) return;
  for (std::size_t g = 0; g < n; ++g) {
    out->angle[g] = restricted_angle(user, nu, input.autonomy_twists[g].cwiseProduct(keep));
  }
}

}  // namespace telos::models
