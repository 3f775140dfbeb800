#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "telos/core/check.hpp"
#include "telos/models/inference/belief.hpp"

namespace telos::models {

/// The goal-change model of Eq. 10 in closed form (docs/model.md, RBII): for n >= 2 goals,
/// `b̄(g) = (1 − Δ) b(g) + Δ/(n−1) (1 − b(g))`, and `b̄ = b` for one goal. O(n), in log space:
/// writes `log b̄(g)` into `log_out` (which may be `belief`'s own log buffer).
/// @pre `delta` in [0, (n−1)/n], `log_out.size() == belief.size()`.
void predict_transition(const Belief& belief, double delta, std::span<double> log_out);

/// Δ over a step of `dt_s` seconds for a goal-switch rate `rate_hz` (docs/model.md): the chance a
/// continuous-time Markov chain which leaves its goal at rate h and jumps uniformly to one of
/// the other n − 1 goals is elsewhere after Δt,
/// `Δ(Δt) = (n−1)/n · (1 − exp(−h·Δt·n/(n−1)))`, 0 for one goal. Always in [0, (n−1)/n];
/// `Δ ≈ h·Δt` for small Δt; two steps of Δt compose (Eq. 10) to one of 2Δt.
/// @pre rate_hz >= 0 and dt_s >= 0, both finite; n_goals >= 1.
[[nodiscard]] double switch_delta(double rate_hz, double dt_s, std::size_t n_goals);

/// The n×n matrix `T(i, j) = P(g_t = i | g_{t−1} = j)` of Eq. 10 (columns sum to 1), for tests
/// and documentation: the closed form above is `T b`. @pre n >= 1, Δ in range.
[[nodiscard]] Eigen::MatrixXd transition_matrix(std::size_t n_goals, double delta);

/// Adds one source's log-likelihoods to `fused` (the product of likelihoods, Eq. 4), shifted
/// so that the source's largest entry is 0: adding a constant to a source changes nothing.
/// A source whose entries are all `-inf` contributes nothing and the call returns false.
/// @pre no entry of `source` is NaN or `+inf` (aborts); equal sizes.
bool fuse_log_likelihood(std::span<const double> source, std::span<double> fused);

/// `fuse_log_likelihood` for a source whose log-likelihoods are `scale · x(g)` with `scale <= 0`
/// and `x_min = min_g x(g)` known: `fused(g) += scale · x(g) − scale · x_min` (when `first`,
/// `fused(g) = …` instead, as `shift_to_zero_max` of a first source). Rounding is monotone, so
/// `scale · x_min` is exactly the largest of the rounded `scale · x(g)`: one pass gives bit for
/// bit what the general fusion gives. @pre x finite and non-empty, `x_min` its minimum, `scale`
/// finite and <= 0 (−0 included), `scale · x_min` finite; equal sizes.
inline void fuse_scaled(std::span<const double> x, double x_min, double scale,
                        std::span<double> fused, bool first) {
  const double m = x_min * scale;
  const std::size_t n = x.size();
  if (first) {
    for (std::size_t i = 0; i < n; ++i) fused[i] = x[i] * scale - m;
  } else {
    for (std::size_t i = 0; i < n; ++i) fused[i] += x[i] * scale - m;
  }
}

/// One source's log-likelihoods at a step in the scaled form of `fuse_scaled`: `scale · x(g)`,
/// with `x_min = min_g x(g)`, under the same preconditions.
struct ScaledTerm {
  std::span<const double> x;  ///< the source's values, one per goal
  double x_min = 0.0;         ///< their minimum
  double scale = 0.0;         ///< finite and <= 0
};

/// `fused(g) = Σ_k (x_k(g) · scale_k − x_min_k · scale_k)` over `terms` (0 when there is none),
/// added left to right: what `fuse_scaled` of each term into a zeroed `fused` (the first with
/// `first`) gives, bit for bit. Element by element, so a term may read `fused` itself.
/// @pre at most two terms, each as for `fuse_scaled`, all of `fused`'s size.
inline void fuse_scaled_terms(std::span<const ScaledTerm> terms, std::span<double> fused) {
  TELOS_CHECK(terms.size() <= 2, "at most two scaled terms");
  const std::size_t n = fused.size();
  if (terms.empty()) {
    std::fill(fused.begin(), fused.end(), 0.0);
    return;
  }
  TELOS_CHECK(terms[0].x.size() == n && terms.back().x.size() == n, "one value per goal");
  const double* x0 = terms[0].x.data();
  const double s0 = terms[0].scale;
  const double m0 = terms[0].x_min * s0;  // as fuse_scaled: the largest of the scaled values
  double* out = fused.data();
  if (terms.size() == 1) {
    for (std::size_t i = 0; i < n; ++i) out[i] = x0[i] * s0 - m0;
    return;
  }
  const double* x1 = terms[1].x.data();
  const double s1 = terms[1].scale;
  const double m1 = terms[1].x_min * s1;
  // fuse_scaled of the first term, then `+=` of the second's: (x0 s0 − m0) + (x1 s1 − m1).
  for (std::size_t i = 0; i < n; ++i) out[i] = (x0[i] * s0 - m0) + (x1[i] * s1 - m1);
}

/// The smallest of `values` when every one is finite, else NaN (`fuse_scaled` then does not
/// apply: the general fusion handles `-inf` and rejects NaN). @pre values non-empty.
inline double lowest_if_finite(std::span<const double> values) {
  double lowest = std::numeric_limits<double>::infinity();
  double sum = 0.0;  // not finite when some value is NaN or infinite (or they overflow)
  for (const double v : values) {
    lowest = v < lowest ? v : lowest;
    sum += v;
  }
  return std::isfinite(sum) ? lowest : std::numeric_limits<double>::quiet_NaN();
}

/// `values − max(values)` in place (the fusion of a single source into zeros); all `-inf` are
/// replaced by 0 (no information). @pre no NaN or `+inf`.
void shift_to_zero_max(std::span<double> values);

/// The coefficients of the closed-form prediction (Eq. 10) for one Δ and goal count:
/// `b̄ = a b + c` with `a = max(0, 1 − Δ n/(n−1))` and `c = Δ/(n−1)` (both 0 for one goal).
/// Three divisions, so an estimator keeps them in its state and recomputes them only when Δ or
/// n change (`update`).
struct TransitionCoefficients {
  bool valid = false;    ///< false until the first `update`
  double delta = 0.0;    ///< the Δ they are for
  std::size_t n = 0;     ///< the goal count they are for
  double a = 0.0;        ///< 1 − Δ n/(n−1), at least 0
  double c = 0.0;        ///< Δ/(n−1)
  bool in_range = true;  ///< Δ <= (n−1)/n · (1 + 1e−15)

  /// Sets the coefficients for Δ = `delta` and `n_goals` goals unless they are already set for
  /// them. @pre n_goals >= 1.
  void update(double d, std::size_t n_goals) {
    if (valid && d == delta && n_goals == n) return;
    recompute(d, n_goals);
  }
  /// Sets the coefficients for Δ = `d` and `n_goals` goals (the three divisions `update` saves
  /// when nothing changed). @pre n_goals >= 1.
  void recompute(double d, std::size_t n_goals);

  friend bool operator==(const TransitionCoefficients&, const TransitionCoefficients&) = default;
};

/// One step of Algorithm 1 (docs/model.md, "Recursive Bayesian intent inference") on `belief`:
/// * first step: `l(g) = fused(g) + log P(g_0)`;
/// * later steps: `l(g) = fused(g) + log b̄(g)` with the transition of Eq. 10;
/// then normalised. When the evidence gives every goal probability 0 (every entry of
/// `fused + log b̄` is `-inf`), the step's evidence is ignored and the belief is the prediction
/// `b̄` (or the prior), so a belief never becomes NaN.
/// @pre equal sizes; `fused` has no NaN or `+inf`; `log_prior` is normalised when `first`.
void rbii_update(std::span<const double> fused, double delta, std::span<const double> log_prior,
                 bool first, Belief* belief);
/// `rbii_update` with the prediction's coefficients already computed for its Δ and goal count.
/// @pre `k` was updated for this step's Δ and `belief->size()` goals.
void rbii_update(std::span<const double> fused, const TransitionCoefficients& k,
                 std::span<const double> log_prior, bool first, Belief* belief);

}  // namespace telos::models
