#include "telos/core/boltzmann_direction.hpp"

#include <cmath>
#include <numbers>

#include "telos/core/check.hpp"

namespace telos {

namespace {

constexpr double kPi = std::numbers::pi;

// θ from exp(−βθ) truncated to [0, π], by inversion.
double truncated_exponential(double beta, RandomStream& rng) {
  const double u = rng.uniform();
  if (beta < 1e-12) return kPi * u;
  // θ = −log(1 − u (1 − e^{−βπ})) / β, written with expm1/log1p for small β.
  return -std::log1p(u * std::expm1(-beta * kPi)) / beta;
}

}  // namespace

double sample_boltzmann_angle(int dimension, double beta, RandomStream& rng) {
  TELOS_CHECK(dimension >= 1 && dimension <= 6, "Boltzmann direction dimension must be 1..6");
  TELOS_CHECK(std::isfinite(beta) && beta >= 0.0, "Boltzmann β must be finite and >= 0");
  if (dimension == 1) {
    // P(θ = π) = e^{−βπ} / (1 + e^{−βπ}) = 1 / (1 + e^{βπ}).
    const double p_flip = 1.0 / (1.0 + std::exp(beta * kPi));
    return rng.uniform() < p_flip ? kPi : 0.0;
  }
  if (dimension == 2) return truncated_exponential(beta, rng);
  const int k = dimension - 2;  // density ∝ e^{−βθ} sin^k θ
  if (beta <= 2.0 * k) {
    // Proposal e^{−βθ} on [0, π], accept with sin^k θ: acceptance stays reasonable for small β.
    for (;;) {
      const double theta = truncated_exponential(beta, rng);
      if (rng.uniform() < std::pow(std::sin(theta), k)) return theta;
    }
  }
  // Proposal Gamma(k + 1, β) ∝ θ^k e^{−βθ} (a sum of k + 1 exponentials), truncated to [0, π],
  // accept with (sin θ / θ)^k <= 1.
  for (;;) {
    double theta = 0.0;
    for (int i = 0; i <= k; ++i) theta += rng.exponential(beta);
    if (theta > kPi) continue;
    const double ratio = theta > 0.0 ? std::sin(theta) / theta : 1.0;
    if (rng.uniform() < std::pow(ratio, k)) return theta;
  }
}

SmallVec sample_boltzmann_direction(const SmallVec& mean, double beta, RandomStream& rng) {
  const auto d = static_cast<int>(mean.size());
  TELOS_CHECK(d >= 1 && d <= 6, "Boltzmann direction dimension must be 1..6");
  TELOS_CHECK(std::abs(mean.norm() - 1.0) < 1e-9, "Boltzmann mean direction must be a unit vector");
  const double theta = sample_boltzmann_angle(d, beta, rng);
  if (d == 1) return theta > 0.0 ? SmallVec(-mean) : mean;
  // A uniformly random unit vector orthogonal to the mean: a Gaussian with the mean projected out.
  SmallVec e(d);
  double norm = 0.0;
  do {
    for (int i = 0; i < d; ++i) e[i] = rng.normal();
    e -= mean.dot(e) * mean;
    norm = e.norm();
  } while (norm < 1e-9);
  e /= norm;
  return std::cos(theta) * mean + std::sin(theta) * e;
}

}  // namespace telos
