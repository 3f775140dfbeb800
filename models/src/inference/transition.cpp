#include "telos/models/inference/transition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "telos/core/check.hpp"
#include "telos/models/inference/log_space.hpp"

namespace telos::models {

namespace {
constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Below this the linear form a·b + c loses relative precision in c (subnormal range).
constexpr double kSmallestLinearFloor = 1e-290;
}  // namespace

void predict_transition(const Belief& belief, double delta, std::span<double> log_out) {
  const std::size_t n = belief.size();
  TELOS_CHECK(log_out.size() == n, "one output per goal");
  const auto logs = belief.log_values();
  if (n == 1 || delta == 0.0) {
    if (log_out.data() != logs.data()) std::copy(logs.begin(), logs.end(), log_out.begin());
    return;
  }
  TransitionCoefficients k;
  k.update(delta, n);
  TELOS_CHECK(delta > 0.0 && k.in_range, "delta out of range");
  // b̄ = (1 − Δ) b + Δ/(n−1) (1 − b) = a b + c with a = 1 − Δ n/(n−1) >= 0, c = Δ/(n−1) > 0.
  const double c = k.c;
  const double a = k.a;
  const auto probs = belief.probabilities();
  if (c >= kSmallestLinearFloor) {
    // c dominates whenever b underflows, so log(a b + c) stays exact to rounding.
    for (std::size_t i = 0; i < n; ++i) log_out[i] = std::log(a * probs[i] + c);
    return;
  }
  const double log_a = a > 0.0 ? std::log(a) : kNegInf;
  const double log_c = std::log(c);
  for (std::size_t i = 0; i < n; ++i) log_out[i] = log_add_exp(log_a + logs[i], log_c);
}

double switch_delta(double rate_hz, double dt_s, std::size_t n_goals) {
  TELOS_CHECK(std::isfinite(rate_hz) && rate_hz >= 0.0, "a switch rate >= 0");
  TELOS_CHECK(std::isfinite(dt_s) && dt_s >= 0.0, "a step length >= 0");
  TELOS_CHECK(n_goals >= 1, "at least one goal");
  if (n_goals == 1) return 0.0;
  const double n = static_cast<double>(n_goals);
  const double ratio = n / (n - 1.0);
  // −expm1 keeps Δ ≈ h·Δt exact for tiny steps, where 1 − exp would cancel.
  return -std::expm1(-rate_hz * dt_s * ratio) / ratio;
}

Eigen::MatrixXd transition_matrix(std::size_t n_goals, double delta) {
  TELOS_CHECK(n_goals >= 1, "at least one goal");
  const auto n = static_cast<Eigen::Index>(n_goals);
  if (n_goals == 1) return Eigen::MatrixXd::Identity(1, 1);
  Eigen::MatrixXd t = Eigen::MatrixXd::Constant(n, n, delta / static_cast<double>(n - 1));
  t.diagonal().setConstant(1.0 - delta);
  return t;
}

bool fuse_log_likelihood(std::span<const double> source, std::span<double> fused) {
  TELOS_CHECK(source.size() == fused.size(), "one log-likelihood per goal");
  double m = kNegInf;
  for (const double v : source) {
    TELOS_CHECK(!std::isnan(v) && v != std::numeric_limits<double>::infinity(),
                "a log-likelihood is never NaN or +inf");
    m = v > m ? v : m;
  }
  if (m == kNegInf) return false;
  for (std::size_t i = 0; i < source.size(); ++i) fused[i] += source[i] - m;
  return true;
}

void shift_to_zero_max(std::span<double> values) {
  double m = kNegInf;
  for (const double v : values) {
    TELOS_CHECK(!std::isnan(v) && v != std::numeric_limits<double>::infinity(),
                "a log-likelihood is never NaN or +inf");
    m = v > m ? v : m;
  }
  if (m == kNegInf) {
    for (double& v : values) v = 0.0;
    return;
  }
  for (double& v : values) v -= m;
}

void TransitionCoefficients::recompute(double d, std::size_t n_goals) {
  TELOS_CHECK(n_goals >= 1, "at least one goal");
  valid = true;
  delta = d;
  n = n_goals;
  const double nd = static_cast<double>(n_goals);
  c = n_goals > 1 ? d / (nd - 1.0) : 0.0;
  a = n_goals > 1 ? std::max(0.0, 1.0 - d * nd / (nd - 1.0)) : 0.0;
  in_range = n_goals == 1 || d <= (nd - 1.0) / nd * (1.0 + 1e-15);
}

void rbii_update(std::span<const double> fused, double delta, std::span<const double> log_prior,
                 bool first, Belief* belief) {
  TransitionCoefficients k;
  k.update(delta, belief->size());
  rbii_update(fused, k, log_prior, first, belief);
}

void rbii_update(std::span<const double> fused, const TransitionCoefficients& k,
                 std::span<const double> log_prior, bool first, Belief* belief) {
  const std::size_t n = belief->size();
  TELOS_CHECK(fused.size() == n && log_prior.size() == n && k.valid && k.n == n,
              "one entry per goal, and coefficients for this goal count");
  const auto l = belief->mutable_log_values();
  const double delta = k.delta;
  const double c = k.c;
  // The usual steps in one pass: the prediction (or the prior) plus the evidence, and their
  // maximum. The same arithmetic, element by element, as predict_transition and the sum below;
  // the probabilities it reads are not changed before `normalise_with_max`.
  if (first || (n > 1 && delta > 0.0 && c >= kSmallestLinearFloor)) {
    double m = kNegInf;
    if (first) {
      for (std::size_t i = 0; i < n; ++i) {
        const double v = log_prior[i] + fused[i];
        l[i] = v;
        m = v > m ? v : m;
      }
    } else {
      TELOS_CHECK(k.in_range, "delta out of range");
      const double a = k.a;
      // Raw pointers, so nothing is reloaded after each libm call.
      const double* const probs = belief->probabilities().data();
      const double* const f = fused.data();
      double* const out = l.data();
      for (std::size_t i = 0; i < n; ++i) {
        const double v = std::log(a * probs[i] + c) + f[i];
        out[i] = v;
        m = v > m ? v : m;
      }
    }
    if (m != kNegInf) {
      belief->normalise_with_max(m);  // m is the maximum of the sums just stored
      return;
    }
    // Evidence that rules out every goal the prediction allows is ignored for this step.
    if (first) {
      std::copy(log_prior.begin(), log_prior.end(), l.begin());
    } else {
      predict_transition(*belief, delta, l);  // the linear form reads only the probabilities
    }
    belief->normalise();
    return;
  }
  predict_transition(*belief, delta, l);
  double m = kNegInf;
  for (std::size_t i = 0; i < n; ++i) {
    const double v = l[i] + fused[i];
    m = v > m ? v : m;
  }
  // Evidence that rules out every goal the prediction allows is ignored for this step.
  if (m == kNegInf) {
    belief->normalise();
    return;
  }
  for (std::size_t i = 0; i < n; ++i) l[i] += fused[i];
  belief->normalise_with_max(m);  // m is the maximum of the sums just stored
}

}  // namespace telos::models
