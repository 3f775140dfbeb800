#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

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

/// `values − max(values)` in place (the fusion of a single source into zeros); all `-inf` are
/// replaced by 0 (no information). @pre no NaN or `+inf`.
void shift_to_zero_max(std::span<double> values);

/// One step of Algorithm 1 (docs/model.md, "Recursive Bayesian intent inference") on `belief`:
/// * first step: `l(g) = fused(g) + log P(g_0)`;
/// * later steps: `l(g) = fused(g) + log b̄(g)` with the transition of Eq. 10;
/// then normalised. When the evidence gives every goal probability 0 (every entry of
/// `fused + log b̄` is `-inf`), the step's evidence is ignored and the belief is the prediction
/// `b̄` (or the prior), so a belief never becomes NaN.
/// @pre equal sizes; `fused` has no NaN or `+inf`; `log_prior` is normalised when `first`.
void rbii_update(std::span<const double> fused, double delta, std::span<const double> log_prior,
                 bool first, Belief* belief);

}  // namespace telos::models
