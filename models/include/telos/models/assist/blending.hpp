#pragma once

#include "telos/core/eigen.hpp"
#include "telos/models/inference/inference_config.hpp"

namespace telos::models {

/// The blending weight α(C) of docs/model.md (the continuous reading of Eq. 12): 0 for C <= δ1,
/// `δ3 (C − δ1)/(δ2 − δ1)` for δ1 < C <= δ2, δ3 above. Always in [0, δ3], continuous and
/// non-decreasing in C. @pre 0 <= δ1 < δ2 <= 1, δ3 in [0, 1] (as `InferenceConfig::validate`).
[[nodiscard]] double blend_alpha(double confidence, double delta1, double delta2, double delta3);

/// `blend_alpha` with δ1–δ3 from `config`.
[[nodiscard]] double blend_alpha(double confidence, const InferenceConfig& config);

/// Linear blending (Eq. 11): `(1 − α) u_h + α u_r`, on all six components. @pre α in [0, 1].
[[nodiscard]] Twist blend(const Twist& user, const Twist& autonomy, double alpha);

}  // namespace telos::models
