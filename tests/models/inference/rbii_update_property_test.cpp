// Invariants of the belief, the transition and the RBII update (docs/model.md), for random goal
// counts, Δ in range and random log-likelihood sequences with extremes.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <span>
#include <vector>

#include "models/inference/reference_rbii.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/progress_source.hpp"
#include "telos/models/inference/proximity_source.hpp"
#include "telos/models/inference/rbii_estimator.hpp"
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

// The one-pass update (the prediction, the evidence and their maximum in one loop) gives the
// bits of the step-by-step form, on every path: the first step, the linear prediction, Δ = 0,
// one goal, a prediction below the linear form's floor (Δ = 1e-300) and evidence that rules
// out every goal.
RC_GTEST_PROP(RbiiUpdate, OnePassEqualsTheStepByStepFormBitForBit, ()) {
  const std::size_t n = gen_n();
  const Belief start = gen_belief(n);
  const bool first = *rc::gen::arbitrary<bool>();
  const double delta = *rc::gen::weightedOneOf<double>(
      {{1, rc::gen::just(1e-300)}, {4, rc::gen::just(gen_delta(n))}});
  std::vector<double> fused = gen_source(n);
  if (*rc::gen::weightedOneOf<bool>({{1, rc::gen::just(true)}, {5, rc::gen::just(false)}})) {
    std::fill(fused.begin(), fused.end(), kNegInf);  // rules out every goal
  }
  const Belief prior_belief = gen_belief(n);
  const std::vector<double> prior(prior_belief.log_values().begin(),
                                  prior_belief.log_values().end());
  Belief fast = start;
  Belief slow = start;
  rbii_update(fused, n == 1 ? 0.0 : delta, prior, first, &fast);
  testing::reference_rbii_update(fused, n == 1 ? 0.0 : delta, prior, first, &slow);
  RC_ASSERT(testing::same_bits(fast.log_values(), slow.log_values()));
  RC_ASSERT(testing::same_bits(fast.probabilities(), slow.probabilities()));
}

// Every source's one-pass fusion gives the bits of the general one (`log_likelihood`, then
// `shift_to_zero_max` or `fuse_log_likelihood`), as the first source and as a later one, over a
// run of random steps (so the action window fills, empties and is read at idle steps).
RC_GTEST_PROP(ObservationSource, FuseEqualsTheGeneralFusionBitForBit, ()) {
  const std::size_t n = gen_n();
  const double kappa = *rc::gen::element(0.0, 2.0, 37.5);
  const double beta = *rc::gen::element(0.0, 1.0, 4.5, 20.0);
  const double idle_weight = *rc::gen::element(0.0, 0.5, 1.0);
  const ProximitySource proximity(kappa);
  const ActionSource action(beta, 2.0, expected_window_samples(2.0, 10.0), idle_weight);
  const ProgressSource progress(3.0);
  const std::vector<const ObservationSource*> sources = {&proximity, &action, &progress};
  const auto steps = testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 60));
  const bool first = *rc::gen::arbitrary<bool>();
  std::vector<SourceState> fast_state(3), slow_state(3);
  for (std::size_t i = 0; i < 3; ++i) {
    sources[i]->reset(n, &fast_state[i]);
    sources[i]->reset(n, &slow_state[i]);
  }
  std::vector<double> scratch(n), slow_scratch(n);
  for (const StepFeatures& f : steps) {
    const std::vector<double> before = gen_source(n);
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<double> fast_fused = before;
      std::vector<double> slow_fused = before;
      const bool a = sources[i]->fuse(f, &fast_state[i], scratch, fast_fused, first);
      const bool b = sources[i]->fuse_general(f, &slow_state[i], slow_scratch, slow_fused, first);
      RC_ASSERT(a == b);
      RC_ASSERT(testing::same_bits(fast_fused, slow_fused));
      RC_ASSERT(fast_state[i] == slow_state[i]);
    }
  }
}

// RBII-2 through its sources' one-pass fusions and the one-pass update gives, step by step, the
// bits of the step-by-step reference.
RC_GTEST_PROP(RbiiEstimator, Rbii2EqualsTheStepByStepReferenceBitForBit, ()) {
  const std::size_t n = gen_n();
  InferenceConfig c;
  c.beta = *rc::gen::element(0.0, 1.0, 4.5, 20.0);
  c.kappa = *rc::gen::element(0.0, 2.0, 37.5);
  c.idle_action_weight = *rc::gen::element(0.0, 0.5, 1.0);
  c.delta = n == 1 ? 0.0 : gen_delta(n);
  const RbiiEstimator rbii2 = make_rbii2(c);
  testing::ReferenceRbii2 reference(c, n);
  EstimatorState s;
  rbii2.reset(n, &s);
  for (const StepFeatures& f :
       testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 60))) {
    rbii2.step(f, &s);
    reference.step(f);
    RC_ASSERT(testing::same_bits(s.belief.log_values(), reference.belief().log_values()));
    RC_ASSERT(testing::same_bits(s.belief.probabilities(), reference.belief().probabilities()));
  }
}

// Two scaled terms fused in one pass give the bits of `fuse_scaled` of the first (as first)
// and then of the second, also when the second term's values are `fused` itself.
RC_GTEST_PROP(Transition, FuseScaledTermsEqualsOneFuseScaledPerTerm, ()) {
  const std::size_t n = gen_n();
  const auto gen_values = [n] {
    return *rc::gen::container<std::vector<double>>(
        n, rc::gen::map(rc::gen::inRange(0, 3001), [](int k) { return k / 1000.0; }));
  };
  const std::vector<double> x0 = gen_values();
  std::vector<double> x1 = gen_values();
  const double s0 = -*rc::gen::element(0.0, 2.0, 37.5);
  const double s1 = -*rc::gen::element(0.0, 1.0, 4.5, 20.0);
  const double min0 = *std::min_element(x0.begin(), x0.end());
  const double min1 = *std::min_element(x1.begin(), x1.end());
  const std::size_t count = *rc::gen::inRange<std::size_t>(0, 3);
  std::vector<double> slow(n, 0.0);
  if (count >= 1) fuse_scaled(x0, min0, s0, slow, true);
  if (count == 2) fuse_scaled(x1, min1, s1, slow, false);
  std::vector<double> fast = *rc::gen::container<std::vector<double>>(n, gen_log_likelihood());
  const bool in_place = count == 2 && *rc::gen::arbitrary<bool>();
  if (in_place) fast = x1;
  const std::vector<ScaledTerm> terms = {ScaledTerm{x0, min0, s0},
                                         ScaledTerm{in_place ? fast : x1, min1, s1}};
  fuse_scaled_terms(std::span<const ScaledTerm>(terms.data(), count), fast);
  RC_ASSERT(testing::same_bits(fast, slow));
}

// An RBII estimator over any sources in any order (none, the paper's two, the progress source as
// a third, the action first, a source repeated), with distances that are sometimes infinite (so
// the proximity takes its general form), gives step by step the bits of each source fused in
// turn through `log_likelihood` and the step-by-step update.
RC_GTEST_PROP(RbiiEstimator, AnySourcesEqualTheGeneralFusionBitForBit, ()) {
  const std::size_t n = gen_n();
  InferenceConfig c;
  c.delta = n == 1 ? 0.0 : gen_delta(n);
  const double kappa = *rc::gen::element(0.0, 2.0, 37.5);
  const double beta = *rc::gen::element(0.0, 1.0, 4.5, 20.0);
  const double idle_weight = *rc::gen::element(0.0, 0.5, 1.0);
  const auto kinds = *rc::gen::container<std::vector<int>>(*rc::gen::inRange<std::size_t>(0, 4),
                                                           rc::gen::inRange(0, 3));
  std::vector<std::unique_ptr<const ObservationSource>> sources;
  std::vector<std::unique_ptr<const ObservationSource>> twins;  // the same, for the reference
  for (const int k : kinds) {
    for (auto* list : {&sources, &twins}) {
      if (k == 0) list->push_back(std::make_unique<ProximitySource>(kappa));
      if (k == 1) {
        list->push_back(std::make_unique<ActionSource>(
            beta, 2.0, expected_window_samples(2.0, 10.0), idle_weight));
      }
      if (k == 2) list->push_back(std::make_unique<ProgressSource>(3.0));
    }
  }
  const RbiiEstimator rbii("rbii", c, std::move(sources));
  EstimatorState s;
  rbii.reset(n, &s);
  std::vector<SourceState> states(twins.size());
  for (std::size_t i = 0; i < twins.size(); ++i) twins[i]->reset(n, &states[i]);
  Belief reference(n);
  std::vector<double> prior(n), fused(n), scratch(n);
  log_prior(c, prior);
  reference.assign_log(prior);
  bool started = false;
  double last_time_s = 0.0;
  auto steps = testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 40));
  for (StepFeatures& f : steps) {
    // −κ · ∞ is −inf for κ > 0 (at κ = 0 it is NaN, which both reject).
    if (kappa > 0.0 &&
        *rc::gen::weightedOneOf<bool>({{1, rc::gen::just(true)}, {9, rc::gen::just(false)}})) {
      f.distance[*rc::gen::inRange<std::size_t>(0, n)] = std::numeric_limits<double>::infinity();
    }
    rbii.step(f, &s);
    std::fill(fused.begin(), fused.end(), 0.0);
    for (std::size_t i = 0; i < twins.size(); ++i) {
      (void)twins[i]->fuse_general(f, &states[i], scratch, fused, i == 0);
    }
    const double delta = started ? c.step_delta(n, f.time_s - last_time_s, f.action_valid) : 0.0;
    testing::reference_rbii_update(fused, delta, prior, !started, &reference);
    started = true;
    last_time_s = f.time_s;
    RC_ASSERT(testing::same_bits(s.belief.log_values(), reference.log_values()));
    RC_ASSERT(testing::same_bits(s.belief.probabilities(), reference.probabilities()));
    RC_ASSERT(s.belief.decide() == reference.decide());
  }
}

// A belief set from weights computes its logs on the first read: log w(g) − log Σw bit for bit
// (−inf for a zero weight), and a copy taken before that read equals it.
RC_GTEST_PROP(Belief, LogsOfWeightsAreComputedOnTheFirstReadBitForBit, ()) {
  const std::size_t n = gen_n();
  auto w = *rc::gen::container<std::vector<double>>(
      n, rc::gen::weightedOneOf<double>(
             {{1, rc::gen::just(0.0)},
              {4, rc::gen::map(rc::gen::inRange(1, 100001), [](int k) { return k / 1e5; })}}));
  w[*rc::gen::inRange<std::size_t>(0, n)] = 0.25;  // Σw > 0
  double s = 0.0;
  for (const double v : w) s += v;
  std::vector<double> logs(n), probs(n);
  for (std::size_t g = 0; g < n; ++g) {
    probs[g] = w[g] / s;
    logs[g] = w[g] > 0.0 ? std::log(w[g]) - std::log(s) : kNegInf;
  }
  Belief b(n);
  b.assign_weights(w);
  const Belief unread = b;
  RC_ASSERT(testing::same_bits(b.probabilities(), probs));
  RC_ASSERT(testing::same_bits(b.log_values(), logs));
  RC_ASSERT(unread == b);
  RC_ASSERT(testing::same_bits(unread.log_values(), logs));
  // An update that writes in place starts from the same logs.
  Belief c = unread;
  RC_ASSERT(testing::same_bits(c.mutable_log_values(), logs));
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
