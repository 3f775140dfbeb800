#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <span>

#include "telos/models/inference/belief.hpp"

namespace telos::models {

/// The goal-change model of Eq. 10 in closed form (SPEC §3): for n >= 2 goals,
/// `b̄(g) = (1 − Δ) b(g) + Δ/(n−1) (1 − b(g))`, and `b̄ = b` for one goal. O(n), in log space:
/// writes `log b̄(g)` into `log_out` (which may be `belief`'s own log buffer).
/// @pre `delta` in [0, (n−1)/n], `log_out.size() == belief.size()`.
void predict_transition(const Belief& belief, double delta, std::span<double> log_out);

/// The n×n matrix `T(i, j) = P(g_t = i | g_{t−1} = j)` of Eq. 10 (columns sum to 1), for tests
/// and documentation: the closed form above is `T b`. @pre n >= 1, Δ in range.
[[nodiscard]] Eigen::MatrixXd transition_matrix(std::size_t n_goals, double delta);

/// Adds one source's log-likelihoods to `fused` (the product of likelihoods, Eq. 4), shifted
/// so that the source's largest entry is 0: adding a constant to a source changes nothing.
/// A source whose entries are all `-inf` contributes nothing and the call returns false.
/// @pre no entry of `source` is NaN or `+inf` (aborts); equal sizes.
bool fuse_log_likelihood(std::span<const double> source, std::span<double> fused);

/// One step of Algorithm 1 (SPEC §3) on `belief`:
/// * first step: `l(g) = fused(g) + log P(g_0)`;
/// * later steps: `l(g) = fused(g) + log b̄(g)` with the transition of Eq. 10;
/// then normalised. When the evidence gives every goal probability 0 (every entry of
/// `fused + log b̄` is `-inf`), the step's evidence is ignored and the belief is the prediction
/// `b̄` (or the prior), so a belief never becomes NaN.
/// @pre equal sizes; `fused` has no NaN or `+inf`; `log_prior` is normalised when `first`.
void rbii_update(std::span<const double> fused, double delta, std::span<const double> log_prior,
                 bool first, Belief* belief);

}  // namespace telos::models
