#include "telos/core/random_stream.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace telos {
namespace {

// Golden values: the first outputs of fixed streams. They change only if the engine, the seeding
// or a sampler changes — which changes every recorded result, so it must be deliberate.
TEST(RandomStreamGolden, FirstRawOutputs) {
  RandomStream s(0);
  const std::vector<std::uint64_t> got = {s.next_u64(), s.next_u64(), s.next_u64()};
  const std::vector<std::uint64_t> want = {11091344671253066420ULL, 13793997310169335082ULL,
                                           1900383378846508768ULL};
  EXPECT_EQ(got, want);
}

TEST(RandomStreamGolden, FirstUniformsAndNormalsOfADerivedStream) {
  auto s = RandomStream::derive(42, "operator", 0);
  const std::vector<double> u = {s.uniform(), s.uniform(), s.uniform()};
  const std::vector<double> n = {s.normal(), s.normal(), s.normal()};
  const std::vector<double> want_u = {0x1.953fcfe026abp-3, 0x1.1ac0f293fcac1p-1,
                                      0x1.1551cd9ea14bcp-2};
  const std::vector<double> want_n = {-0x1.89e11270c26fp+0, 0x1.0214871cb4f8ep-2,
                                      -0x1.8b2cad72581ap-2};
  EXPECT_EQ(u, want_u);
  EXPECT_EQ(n, want_n);
}

TEST(RandomStream, DerivationDependsOnEveryPart) {
  const auto a = RandomStream::derive(1, "a", 0);
  EXPECT_EQ(a, RandomStream::derive(1, "a", 0));
  EXPECT_NE(a, RandomStream::derive(2, "a", 0));
  EXPECT_NE(a, RandomStream::derive(1, "b", 0));
  EXPECT_NE(a, RandomStream::derive(1, "a", 1));
  EXPECT_NE(a.split("x"), a.split("y"));
}

// Kolmogorov–Smirnov distance of a sample to a CDF.
template <class Cdf>
double ks_distance(std::vector<double> xs, Cdf cdf) {
  std::sort(xs.begin(), xs.end());
  const double n = static_cast<double>(xs.size());
  double d = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double f = cdf(xs[i]);
    d = std::max({d, f - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - f});
  }
  return d;
}

// With 20000 samples the KS critical value at α = 0.001 is 1.95 / sqrt(n) ≈ 0.0138.
constexpr int kSamples = 20000;
constexpr double kKsCritical = 1.95 / 141.42135623730951;

TEST(RandomStreamDistribution, UniformIsUniform) {
  auto s = RandomStream::derive(5, "uniform-test", 0);
  std::vector<double> xs(kSamples);
  for (auto& x : xs) x = s.uniform();
  EXPECT_LT(ks_distance(xs, [](double x) { return x; }), kKsCritical);
  EXPECT_GE(*std::min_element(xs.begin(), xs.end()), 0.0);
  EXPECT_LT(*std::max_element(xs.begin(), xs.end()), 1.0);
}

TEST(RandomStreamDistribution, NormalIsStandardNormal) {
  auto s = RandomStream::derive(5, "normal-test", 0);
  std::vector<double> xs(kSamples);
  for (auto& x : xs) x = s.normal();
  EXPECT_LT(ks_distance(xs, [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }),
            kKsCritical);
}

TEST(RandomStreamDistribution, BelowIsUnbiased) {
  auto s = RandomStream::derive(9, "below-test", 0);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i) ++counts[s.below(7)];
  // Each count is Binomial(70000, 1/7): sd ≈ 92.6; allow 5 sd.
  for (const int c : counts) EXPECT_NEAR(c, 10000, 463);
}

// Streams of two component names from one root seed are uncorrelated: the sample correlation of
// 20000 pairs of normals has sd 1/sqrt(n) ≈ 0.0071; we allow 0.03 (over 4 sd).
TEST(RandomStreamIndependence, TwoNamesFromOneRootAreUncorrelated) {
  for (const std::uint64_t root : {0ULL, 1ULL, 12345ULL}) {
    auto a = RandomStream::derive(root, "operator", 0);
    auto b = RandomStream::derive(root, "interface", 0);
    double sab = 0, saa = 0, sbb = 0, sa = 0, sb = 0;
    for (int i = 0; i < kSamples; ++i) {
      const double x = a.normal();
      const double y = b.normal();
      sa += x;
      sb += y;
      sab += x * y;
      saa += x * x;
      sbb += y * y;
    }
    const double n = kSamples;
    const double cov = sab / n - (sa / n) * (sb / n);
    const double corr =
        cov / std::sqrt((saa / n - sa * sa / (n * n)) * (sbb / n - sb * sb / (n * n)));
    EXPECT_LT(std::abs(corr), 0.03) << "root " << root;
  }
}

RC_GTEST_PROP(RandomStreamProps, SameSeedSameSequence, (std::uint64_t seed)) {
  RandomStream a(seed);
  RandomStream b(seed);
  for (int i = 0; i < 32; ++i) RC_ASSERT(a.next_u64() == b.next_u64());
}

RC_GTEST_PROP(RandomStreamProps, SkippingANormalLeavesTheStreamWhereDrawingOneDoes,
              (std::uint64_t seed)) {
  RandomStream drawn(seed);
  RandomStream skipped(seed);
  const auto draws = *rc::gen::inRange(1, 20);
  for (int i = 0; i < draws; ++i) {
    (void)drawn.normal();
    skipped.skip_normal();
  }
  RC_ASSERT(drawn == skipped);
  RC_ASSERT(drawn.normal() == skipped.normal());
}

RC_GTEST_PROP(RandomStreamProps, UniformRangeRespected, (std::uint64_t seed)) {
  RandomStream s(seed);
  for (int i = 0; i < 64; ++i) {
    const double u = s.uniform(-2.0, 3.0);
    RC_ASSERT(u >= -2.0);
    RC_ASSERT(u < 3.0);
  }
}

}  // namespace
}  // namespace telos
