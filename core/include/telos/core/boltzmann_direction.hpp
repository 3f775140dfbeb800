#pragma once

#include "telos/core/eigen.hpp"
#include "telos/core/random_stream.hpp"

namespace telos {

/// Samples the angle θ ∈ [0, π] between a Boltzmann-rational direction and its mean direction in
/// R^d: on the unit sphere S^(d−1) the density is ∝ exp(−β θ), so θ has density
/// ∝ exp(−β θ) sin^(d−2) θ. For d = 1 the sphere is {±1}: θ = π with probability
/// 1 / (1 + e^(βπ)), else 0.
/// @pre `dimension` in [1, 6], `beta >= 0` and finite (checked: aborts otherwise).
[[nodiscard]] double sample_boltzmann_angle(int dimension, double beta, RandomStream& rng);

/// A unit direction around the unit `mean` (dimension 1–6) whose angle to `mean` follows
/// `sample_boltzmann_angle`, in a uniformly random direction orthogonal to `mean`.
/// @pre `mean` has unit norm (within 1e-9), `beta >= 0` and finite.
[[nodiscard]] SmallVec sample_boltzmann_direction(const SmallVec& mean, double beta,
                                                  RandomStream& rng);

}  // namespace telos
