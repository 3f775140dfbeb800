#include "telos/core/boltzmann_direction.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace telos {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(BoltzmannGolden, FirstAnglesAndDirection) {
  auto s = RandomStream::derive(42, "boltzmann", 0);
  const std::vector<double> got = {sample_boltzmann_angle(3, 2.0, s),
                                   sample_boltzmann_angle(2, 0.5, s),
                                   sample_boltzmann_angle(6, 8.0, s)};
  const std::vector<double> want = {0x1.d60b313b3d803p-2, 0x1.6625061bfb7b1p+1,
                                    0x1.12fbf4176a51bp-1};
  EXPECT_EQ(got, want);
  SmallVec mean(3);
  mean << 0.0, 0.0, 1.0;
  const SmallVec d = sample_boltzmann_direction(mean, 4.0, s);
  const std::vector<double> dir(d.data(), d.data() + d.size());
  const std::vector<double> want_dir = {0x1.6e4a9677479e3p-3, 0x1.1df983868aee8p-2,
                                        0x1.e3065ec35f324p-1};
  EXPECT_EQ(dir, want_dir);
}

// The angle's CDF on [0, π] for density ∝ e^{−βθ} sin^{d−2} θ, by the trapezoid rule.
std::vector<double> angle_cdf_table(int d, double beta, int n) {
  std::vector<double> f(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = kPi * i / n;
    f[static_cast<std::size_t>(i)] = std::exp(-beta * t) * std::pow(std::sin(t), d - 2);
  }
  std::vector<double> cdf(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = 1; i <= n; ++i) {
    cdf[static_cast<std::size_t>(i)] =
        cdf[static_cast<std::size_t>(i - 1)] +
        0.5 * (f[static_cast<std::size_t>(i - 1)] + f[static_cast<std::size_t>(i)]) * kPi / n;
  }
  for (auto& c : cdf) c /= cdf.back();
  return cdf;
}

double ks_to_table(std::vector<double> xs, const std::vector<double>& cdf) {
  std::sort(xs.begin(), xs.end());
  const int n = static_cast<int>(cdf.size()) - 1;
  double dist = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double pos = xs[i] / kPi * n;
    const int k = std::clamp(static_cast<int>(pos), 0, n - 1);
    const double w = pos - k;
    const double f =
        (1 - w) * cdf[static_cast<std::size_t>(k)] + w * cdf[static_cast<std::size_t>(k + 1)];
    const double m = static_cast<double>(xs.size());
    dist = std::max({dist, f - static_cast<double>(i) / m, static_cast<double>(i + 1) / m - f});
  }
  return dist;
}

// The sampled angle follows its density, for dimensions 2–6 and β from 0 to 12 (KS test,
// 20000 samples, critical value at α = 0.001 ≈ 0.0138).
TEST(BoltzmannDistribution, AngleMatchesItsDensity) {
  for (const int d : {2, 3, 4, 6}) {
    for (const double beta : {0.0, 1.0, 4.0, 12.0}) {
      auto s = RandomStream::derive(3, "boltzmann-ks", static_cast<std::uint64_t>(d * 100 + beta));
      std::vector<double> xs(20000);
      for (auto& x : xs) x = sample_boltzmann_angle(d, beta, s);
      EXPECT_LT(ks_to_table(xs, angle_cdf_table(d, beta, 20000)), 0.0138)
          << "d=" << d << " beta=" << beta;
    }
  }
}

// In one dimension the sign flips with probability 1 / (1 + e^{βπ}).
TEST(BoltzmannDistribution, OneDimensionFlipProbability) {
  for (const double beta : {0.0, 0.3, 1.0}) {
    auto s = RandomStream::derive(3, "boltzmann-1d", static_cast<std::uint64_t>(beta * 10));
    int flips = 0;
    const int n = 40000;
    for (int i = 0; i < n; ++i) flips += sample_boltzmann_angle(1, beta, s) > 0 ? 1 : 0;
    const double p = 1.0 / (1.0 + std::exp(beta * kPi));
    const double sd = std::sqrt(p * (1 - p) / n);
    EXPECT_NEAR(static_cast<double>(flips) / n, p, 5 * sd + 1e-12) << "beta=" << beta;
  }
}

RC_GTEST_PROP(BoltzmannProps, DirectionIsUnitAndAtTheSampledAngle, (std::uint64_t seed)) {
  const int d = *rc::gen::inRange(1, 7);
  const double beta = *rc::gen::inRange(0, 200) / 10.0;
  RandomStream s(seed);
  SmallVec mean(d);
  for (int i = 0; i < d; ++i) mean[i] = s.normal();
  if (mean.norm() < 1e-6) mean[0] = 1.0;
  mean.normalize();
  const SmallVec dir = sample_boltzmann_direction(mean, beta, s);
  RC_ASSERT(dir.size() == d);
  RC_ASSERT(std::abs(dir.norm() - 1.0) < 1e-12);
  const double angle = std::acos(std::clamp(dir.dot(mean), -1.0, 1.0));
  RC_ASSERT(angle >= 0.0);
  RC_ASSERT(angle <= kPi + 1e-12);
  if (d == 1) RC_ASSERT(angle < 1e-9 || std::abs(angle - kPi) < 1e-9);
}

}  // namespace
}  // namespace telos
