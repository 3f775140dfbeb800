// Invariants of the belief, the transition and the RBII update (docs/model.md), for random goal
// counts, Δ in range and random log-likelihood sequences with extremes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

rc::Gen<double> gen_log_likelihood() {
  return rc::gen::weightedOneOf<double>(
      {{1, rc::gen::element(kNegInf, -1e6, 1e6, 0.0)},
       {3, rc::gen::map(rc::gen::inRange(-50000, 50001), [](int k) { return k / 1000.0; })}});
}

// n log-likelihoods, not all −inf.
std::vector<double> gen_source(std::size_t n) {
  auto v = *rc::gen::container<std::vector<double>>(n, gen_log_likelihood());
  if (std::all_of(v.begin(), v.end(), [](double x) { return x == kNegInf; })) {
    v[*rc::gen::inRange<std::size_t>(0, n)] = *rc::gen::inRange(-100, 100);
  }
  return v;
}

std::size_t gen_n() { return *rc::gen::inRange<std::size_t>(1, 65); }

double gen_delta(std::size_t n) {
  const double hi = (static_cast<double>(n) - 1.0) / static_cast<double>(n);
  const int k = *rc::gen::weightedOneOf<int>(
      {{1, rc::gen::just(0)}, {1, rc::gen::just(1000)}, {4, rc::gen::inRange(0, 1001)}});
  return k == 1000 ? hi : hi * k / 1000.0;
}

// A random normalised belief with some zero entries.
Belief gen_belief(std::size_t n) {
  Belief b(n);
  b.assign_log(gen_source(n));
  return b;
}

// Steps: each a list of sources (each n values).
using Steps = std::vector<std::vector<std::vector<double>>>;
Steps gen_steps(std::size_t n) {
  const auto t = *rc::gen::inRange<std::size_t>(1, 8);
  Steps steps(t);
  for (auto& s : steps) {
    const auto k = *rc::gen::inRange<std::size_t>(0, 4);
    for (std::size_t i = 0; i < k; ++i) s.push_back(gen_source(n));
  }
  return steps;
}

void expect_valid(const Belief& b) {
  double s = 0.0;
  for (const double p : b.probabilities()) {
    RC_ASSERT(std::isfinite(p));
    RC_ASSERT(p >= 0.0);
    s += p;
  }
  RC_ASSERT(std::abs(s - 1.0) <= 1e-12);
  for (const double l : b.log_values()) RC_ASSERT(!std::isnan(l) && l < 1e-12);
}

// Runs the update over `steps` from `log_prior`; returns the final belief.
Belief run(const Steps& steps, double delta, const std::vector<double>& log_prior) {
  const std::size_t n = log_prior.size();
  Belief b(n);
  std::vector<double> fused(n);
  for (std::size_t t = 0; t < steps.size(); ++t) {
    std::fill(fused.begin(), fused.end(), 0.0);
    for (const auto& s : steps[t]) fuse_log_likelihood(s, fused);
    rbii_update(fused, delta, log_prior, t == 0, &b);
    expect_valid(b);
  }
  return b;
}

std::vector<double> uniform_prior(std::size_t n) {
  return std::vector<double>(n, -std::log(static_cast<double>(n)));
}

RC_GTEST_PROP(RbiiUpdate, BeliefsAreFiniteNonNegativeAndSumToOne, ()) {
  const auto n = gen_n();
  (void)run(gen_steps(n), gen_delta(n), uniform_prior(n));
}

RC_GTEST_PROP(RbiiUpdate, EvidenceRulingOutEveryGoalIsIgnored, ()) {
  const auto n = gen_n();
  const double delta = gen_delta(n);
  Belief b = run(gen_steps(n), delta, uniform_prior(n));
  std::vector<double> predicted(n);
  predict_transition(b, delta, predicted);
  std::vector<double> fused(n, kNegInf);
  rbii_update(fused, delta, uniform_prior(n), false, &b);
  expect_valid(b);
  Belief expected(n);
  expected.assign_log(predicted);
  for (std::size_t g = 0; g < n; ++g) RC_ASSERT(b.probability(g) == expected.probability(g));
}

RC_GTEST_PROP(RbiiUpdate, PermutingGoalsPermutesBeliefs, ()) {
  const auto n = gen_n();
  const double delta = gen_delta(n);
  const auto steps = gen_steps(n);
  auto prior = gen_source(n);
  for (double& v : prior) v = std::isfinite(v) ? std::clamp(v, -30.0, 30.0) : -30.0;
  Belief pb(n);
  pb.assign_log(prior);
  prior.assign(pb.log_values().begin(), pb.log_values().end());
  // perm[i] is the new index of goal i.
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  RandomStream rng(*rc::gen::arbitrary<std::uint64_t>());
  for (std::size_t i = n; i > 1; --i) std::swap(perm[i - 1], perm[rng.below(i)]);
  const auto permute = [&](const std::vector<double>& v) {
    std::vector<double> out(n);
    for (std::size_t i = 0; i < n; ++i) out[perm[i]] = v[i];
    return out;
  };
  Steps permuted = steps;
  for (auto& s : permuted) {
    for (auto& src : s) src = permute(src);
  }
  const Belief a = run(steps, delta, prior);
  const Belief b = run(permuted, delta, permute(prior));
  for (std::size_t i = 0; i < n; ++i) {
    RC_ASSERT(std::abs(a.probability(i) - b.probability(perm[i])) <= 1e-12);
  }
}

RC_GTEST_PROP(RbiiUpdate, AddingAConstantToOneSourceChangesNothing, ()) {
  const auto n = gen_n();
  const double delta = gen_delta(n);
  const auto steps = gen_steps(n);
  Steps shifted = steps;
  const double c = *rc::gen::element(-1e6, -1.0, 0.5, 3e3, 1e6);
  for (auto& s : shifted) {
    if (s.empty()) continue;
    for (double& v : s[0]) v += c;
  }
  const Belief a = run(steps, delta, uniform_prior(n));
  const Belief b = run(shifted, delta, uniform_prior(n));
  // Shifting by the source's maximum cancels c up to the rounding of values near |c| + 1e6.
  for (std::size_t g = 0; g < n; ++g)
    RC_ASSERT(std::abs(a.probability(g) - b.probability(g)) <= 1e-8);
}

RC_GTEST_PROP(Transition, ClosedFormEqualsTheMatrixOfEq10, ()) {
  const auto n = gen_n();
  const double delta = gen_delta(n);
  const Belief b = gen_belief(n);
  std::vector<double> out(n);
  predict_transition(b, delta, out);
  const Eigen::VectorXd bv =
      Eigen::Map<const Eigen::VectorXd>(b.probabilities().data(), static_cast<Eigen::Index>(n));
  const Eigen::VectorXd expected = transition_matrix(n, delta) * bv;
  for (std::size_t g = 0; g < n; ++g) {
    RC_ASSERT(std::abs(std::exp(out[g]) - expected[static_cast<Eigen::Index>(g)]) <= 1e-12);
  }
  const Eigen::MatrixXd t = transition_matrix(n, delta);
  RC_ASSERT((t.colwise().sum().array() - 1.0).abs().maxCoeff() <= 1e-12);
}

RC_GTEST_PROP(Transition, LargestDeltaMakesThePredictionUniform, ()) {
  const auto n = gen_n();
  const double delta = (static_cast<double>(n) - 1.0) / static_cast<double>(n);
  const Belief b = gen_belief(n);
  std::vector<double> out(n);
  predict_transition(b, delta, out);
  for (const double l : out)
    RC_ASSERT(std::abs(std::exp(l) - 1.0 / static_cast<double>(n)) <= 1e-12);
}

RC_GTEST_PROP(RbiiUpdate, ZeroDeltaWithUninformativeSourcesKeepsTheBelief, ()) {
  const auto n = gen_n();
  const Belief before = gen_belief(n);
  Belief b = before;
  std::vector<double> fused(n, 0.0);
  const auto k = *rc::gen::inRange<std::size_t>(0, 4);
  for (std::size_t i = 0; i < k; ++i) {
    const double c = *rc::gen::element(-1e6, -3.0, 0.0, 7.5, 1e6);
    fuse_log_likelihood(std::vector<double>(n, c), fused);
  }
  rbii_update(fused, 0.0, uniform_prior(n), false, &b);
  for (std::size_t g = 0; g < n; ++g) {
    RC_ASSERT(std::abs(b.probability(g) - before.probability(g)) <= 1e-12);
  }
}

RC_GTEST_PROP(RbiiUpdate, EvidenceForAGoalRaisesItAgainstEveryOther, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 65);
  const double delta = gen_delta(n);
  const Belief start = gen_belief(n);
  const auto sources = gen_steps(n)[0];
  const auto g = *rc::gen::inRange<std::size_t>(0, n);
  const double e = *rc::gen::inRange(1, 10000) / 1000.0;
  std::vector<double> fused(n, 0.0);
  for (const auto& s : sources) fuse_log_likelihood(s, fused);
  Belief without = start;
  rbii_update(fused, delta, uniform_prior(n), false, &without);
  std::vector<double> evidence(n, 0.0);
  evidence[g] = e;
  fuse_log_likelihood(evidence, fused);
  Belief with = start;
  rbii_update(fused, delta, uniform_prior(n), false, &with);
  const auto lw = with.log_values();
  const auto lo = without.log_values();
  RC_PRE(std::isfinite(lo[g]));
  for (std::size_t h = 0; h < n; ++h) {
    if (h == g || !std::isfinite(lo[h])) continue;
    RC_ASSERT((lw[g] - lw[h]) > (lo[g] - lo[h]));
    RC_ASSERT(with.probability(g) >= without.probability(g));
  }
}

RC_GTEST_PROP(Belief, ConfidenceIsInUnitIntervalAndOneExactlyWhenOneGoalHoldsAllMass, ()) {
  const auto n = gen_n();
  const Belief b = gen_belief(n);
  const double c = b.confidence();
  RC_ASSERT(c >= 0.0 && c <= 1.0);
  const double top = b.probability(b.map_index());
  std::size_t nonzero = 0;
  for (const double p : b.probabilities()) nonzero += p > 0.0 ? 1 : 0;
  RC_ASSERT((c == 1.0) == (nonzero == 1));
  for (std::size_t g = 0; g < n; ++g) RC_ASSERT(b.probability(g) <= top);
  for (std::size_t g = 0; g < b.map_index(); ++g) RC_ASSERT(b.probability(g) < top);
}

TEST(Belief, OneGoalHoldingAllMassHasConfidenceOne) {
  Belief b(4);
  b.assign_log(std::vector<double>{kNegInf, 2.0, kNegInf, kNegInf});
  EXPECT_EQ(b.confidence(), 1.0);
  EXPECT_EQ(b.map_index(), 1u);
  b.assign_log(std::vector<double>{0.0, 0.0, -1.0, kNegInf});
  EXPECT_EQ(b.map_index(), 0u);  // tie between 0 and 1 goes to 0
  EXPECT_EQ(b.confidence(), 0.0);
  EXPECT_EQ(Belief(1).confidence(), 1.0);
}

TEST(RbiiUpdate, UnderflowInLinearSpaceStaysExactInLogSpace) {
  // Two goals, Δ = 0: log-likelihood difference 2000 nats; e^−2000 underflows to 0 in linear
  // space, but the log belief keeps it: l(B) − l(A) = −2000 exactly.
  Belief b(2);
  rbii_update(std::vector<double>{0.0, -2000.0}, 0.0,
              std::vector<double>{std::log(0.5), std::log(0.5)}, true, &b);
  EXPECT_EQ(b.probability(1), 0.0);
  EXPECT_DOUBLE_EQ(b.log_values()[1] - b.log_values()[0], -2000.0);
  // Evidence the other way of 1999 nats leaves B 1 nat behind.
  rbii_update(std::vector<double>{0.0, 1999.0}, 0.0, std::vector<double>{0, 0}, false, &b);
  EXPECT_NEAR(b.probability(1), 1.0 / (1.0 + std::exp(1.0)), 1e-12);
}

}  // namespace
}  // namespace telos::models
