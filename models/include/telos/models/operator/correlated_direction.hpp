#pragma once

#include "telos/core/eigen.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/operator/operator_params.hpp"

namespace telos::models {

/// The direction error of the `correlated` operator model (docs/operator.md): a rotation vector
/// e whose components are independent Ornstein–Uhlenbeck processes with time constant
/// `correlation_time_s` (τ) and stationary s.d. `direction_error_sd_rad` (σ), plus a constant
/// rotation of `direction_bias_rad` about the vertical axis. Per tick of length dt,
/// e ← a e + σ √(1 − a²) n with a = exp(−dt / τ) and n standard normal, so consecutive commands
/// share their error: its autocorrelation at lag Δ is exp(−Δ / τ).
class CorrelatedDirection {
 public:
  /// @pre `params` validated and `dt_s` > 0.
  CorrelatedDirection(const OperatorParams& params, double dt_s);

  /// Draws e from the stationary distribution (each component N(0, σ²)).
  void start(Vec3* error, RandomStream& rng) const;
  /// One tick of the process (three normal draws).
  void advance(Vec3* error, RandomStream& rng) const;
  /// The commanded unit direction for the wanted unit direction `mean` of a mode's subspace:
  /// rotated by exp([e + b ẑ]×) for a 3-D subspace (each 3-D block of a 6-D one); for a 1-D
  /// subspace `mean` times cos(e_x + b), which turns the sign when the error exceeds π/2.
  [[nodiscard]] SmallVec apply(const SmallVec& mean, const Vec3& error) const;

 private:
  double decay_ = 0.0;
  double drive_ = 0.0;
  double sd_ = 0.0;
  double bias_ = 0.0;
};

}  // namespace telos::models
