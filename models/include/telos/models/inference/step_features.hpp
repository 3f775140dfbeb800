#pragma once

#include <cstddef>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/inference_input.hpp"

namespace telos::models {

/// The per-step observations every estimator reads, computed once per step from an
/// `InferenceInput` (and independent of β, κ, Δ and λ, so β fitting can compute them once).
struct StepFeatures {
  double time_s = 0.0;
  Vec3 position = Vec3::Zero();  ///< end-effector position (m)
  std::vector<double> distance;  ///< θ^d(g) = |p_ee − p_g| (m), docs/model.md, "Proximity"
  bool action_valid = false;     ///< true when this step has an action sample (docs/model.md)
  std::vector<double> angle;     ///< a(g) in [0, π] (rad), meaningful when `action_valid`
  int action_dims = 0;           ///< how many twist components the sample compares (1–6)
  double action_norm = 0.0;      ///< |u_h| on the compared components, when `action_valid`

  /// Sizes the per-goal vectors. Allocates only when `n_goals` grows.
  void resize(std::size_t n_goals);
  [[nodiscard]] std::size_t size() const { return distance.size(); }

  friend bool operator==(const StepFeatures&, const StepFeatures&) = default;
};

/// Norms below this count as "no command" (docs/model.md, "Boltzmann-rational action").
inline constexpr double kTwistEpsilon = 1e-9;

/// The angle sample (docs/model.md) between u_h and u_r on the compared components `mask`: arccos
/// of the clamped cosine, or π/2 when |u_r| vanishes there. @pre |u_h| on `mask` > 1e-9.
[[nodiscard]] double action_angle(const Twist& user, const Twist& autonomy, const TwistMask& mask);

/// The components the action source compares for `mode` under `subspace`: the mode's own
/// (none for finger) or all six.
[[nodiscard]] TwistMask compared_components(ControlMode mode, ActionSubspace subspace);

/// Fills `out` from `input`: distances for every goal, and an action sample for every goal when
/// the user's command is valid and non-zero on the compared components.
/// @pre `input.goals` and `input.autonomy_twists` have the same size >= 1. Does not allocate
/// once `out` is sized for that many goals.
void compute_step_features(const InferenceInput& input, ActionSubspace subspace, StepFeatures* out);

}  // namespace telos::models
