#include "telos/models/inference/adaptive_rbii_estimator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "telos/core/check.hpp"
#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/log_space.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Below this, sums of probabilities lose relative precision (subnormal range).
constexpr double kSmallestLinear = 1e-290;
constexpr std::size_t kMaxGridPoints = 256;  // InferenceConfig's bound on beta_grid_points

// log Z_d(β): E[e^(−βa)] under the angle density s_d(a) ∝ sin^(d−2) a of d compared
// components, in closed form from ∫₀^π e^(−βa) sin(ma) da = m (1 − (−1)^m E) / (β² + m²) and
// ∫₀^π e^(−βa) cos(ma) da = β (1 − (−1)^m E) / (β² + m²), E = e^(−βπ), with sin² a, sin³ a and
// sin⁴ a written as sums of sin(ma) and cos(ma). @pre β > 0.
double log_normaliser_of(double beta, int dims) {
  const double e = std::exp(-beta * std::numbers::pi);
  const double b2 = beta * beta;
  const double pi = std::numbers::pi;
  switch (dims) {
    case 1:  // a ∈ {0, π}, each with weight ½
      return std::log(0.5 * (1.0 + e));
    case 2:  // uniform on [0, π]
      return std::log((1.0 - e) / (beta * pi));
    case 3:  // sin a / 2
      return std::log((1.0 + e) / (2.0 * (b2 + 1.0)));
    case 4:  // sin² a / (π/2)
      return std::log(2.0 * (1.0 - e) / (beta * (b2 + 4.0)) / (pi / 2.0));
    case 5:  // sin³ a / (4/3)
      return std::log(6.0 * (1.0 + e) / ((b2 + 1.0) * (b2 + 9.0)) / (4.0 / 3.0));
    default:  // d = 6: sin⁴ a / (3π/8), sin⁴ = (3 − 4 cos 2a + cos 4a) / 8
      return std::log((1.0 - e) * (3.0 / beta - 4.0 * beta / (b2 + 4.0) + beta / (b2 + 16.0)) /
                      8.0 / (3.0 * pi / 8.0));
  }
}

// log Σ exp over a strided run of `count` values starting at `first`.
double log_sum_strided(const double* first, std::size_t count, std::size_t stride) {
  double m = kNegInf;
  for (std::size_t i = 0; i < count; ++i) m = std::max(m, first[i * stride]);
  if (m == kNegInf) return kNegInf;
  double sum = 0.0;
  for (std::size_t i = 0; i < count; ++i) sum += std::exp(first[i * stride] - m);
  return m + std::log(sum);
}

}  // namespace

AdaptiveRbiiEstimator::AdaptiveRbiiEstimator(const InferenceConfig& config)
    : config_(config),
      beta_(config.beta_grid()),
      expected_samples_(expected_window_samples(config.window_s, config.rate_hz)) {
  TELOS_CHECK(!beta_.empty() && beta_.size() <= kMaxGridPoints, "a grid of 1–256 points");
  for (const double b : beta_) {
    std::array<double, 6> z{};
    for (int d = 1; d <= 6; ++d) z[static_cast<std::size_t>(d - 1)] = log_normaliser_of(b, d);
    log_z_.push_back(z);
  }
}

double AdaptiveRbiiEstimator::log_normaliser(std::size_t k, int dims) const {
  TELOS_CHECK(k < beta_.size() && dims >= 1 && dims <= 6, "a grid point and 1–6 components");
  return log_z_[k][static_cast<std::size_t>(dims - 1)];
}

void AdaptiveRbiiEstimator::reset(std::size_t n_goals, EstimatorState* state) const {
  const std::size_t k = beta_.size();
  state->belief.resize(n_goals);
  state->log_prior.resize(n_goals);
  log_prior(config_, state->log_prior);
  state->belief.assign_log(state->log_prior);
  state->sources.resize(1);
  state->sources[0].window.reset(n_goals, expected_samples_);
  state->fused.assign(n_goals, 0.0);
  state->source_out.assign(n_goals, 0.0);
  state->joint.resize(n_goals * k);
  state->beta_mass.assign(k, -std::log(static_cast<double>(k)));
  state->joint_prob.resize(n_goals * k);
  for (std::size_t g = 0; g < n_goals; ++g) {
    for (std::size_t j = 0; j < k; ++j) {
      state->joint[g * k + j] = state->log_prior[g] + state->beta_mass[j];
      state->joint_prob[g * k + j] = std::exp(state->joint[g * k + j]);
    }
  }
  double mean = 0.0;
  for (const double b : beta_) mean += b;
  state->beta_mean = mean / static_cast<double>(k);
  state->action_dims = 0;
  state->started = false;
  state->last_time_s = 0.0;
  state->record_decision();
}

void AdaptiveRbiiEstimator::predict(double delta, EstimatorState* state) const {
  if (delta <= 0.0) return;
  // Goals change as in RBII within each β: P̄(g, k) = a P(g, k) + c P(k), with
  // a = 1 − Δ n/(n−1) and c = Δ/(n−1) (Eq. 10 applied to the joint).
  const std::size_t n = state->belief.size();
  const std::size_t k = beta_.size();
  TransitionCoefficients coefficients;
  coefficients.update(delta, n);
  const double a = coefficients.a;
  const double log_a = a > 0.0 ? std::log(a) : kNegInf;
  const double c = coefficients.c;
  const double log_c = std::log(c);
  std::array<double, kMaxGridPoints> c_mass{};  // c P(k)
  for (std::size_t j = 0; j < k; ++j) c_mass[j] = c * std::exp(state->beta_mass[j]);
  bool linear = true;
  for (std::size_t j = 0; j < k; ++j) linear &= c_mass[j] >= kSmallestLinear;
  double* l = state->joint.data();
  const double* p = state->joint_prob.data();
  if (linear) {  // the usual case, without a per-element branch
    for (std::size_t g = 0; g < n; ++g, l += k, p += k) {
      for (std::size_t j = 0; j < k; ++j) l[j] = std::log(a * p[j] + c_mass[j]);
    }
    return;
  }
  for (std::size_t g = 0; g < n; ++g) {
    for (std::size_t j = 0; j < k; ++j) {
      const std::size_t i = g * k + j;
      // As in predict_transition: log(a p + c P(k)) is exact while c P(k) is a normal number
      // (it dominates wherever p underflows); below that, the log-space form.
      l[i] = c_mass[j] >= kSmallestLinear ? std::log(a * p[i] + c_mass[j])
                                          : log_add_exp(log_a + l[i], log_c + state->beta_mass[j]);
    }
  }
}

void AdaptiveRbiiEstimator::add_evidence(const StepFeatures& features,
                                         EstimatorState* state) const {
  const std::size_t n = features.size();
  const std::size_t k = beta_.size();
  for (std::size_t g = 0; g < n; ++g) state->fused[g] = -config_.kappa * features.distance[g];
  shift_to_zero_max(state->fused);
  if (features.action_valid) state->action_dims = features.action_dims;
  const bool has = ActionSource::update_mean(features, config_.window_s, &state->sources[0].window,
                                             state->source_out);
  // An idle step's stale window counts with weight w (InferenceConfig::idle_action_weight).
  const double w = features.action_valid ? 1.0 : config_.idle_action_weight;
  const bool act = has && state->action_dims > 0 && w > 0.0;
  double* l = state->joint.data();
  const double* fused = state->fused.data();
  if (!act) {
    for (std::size_t g = 0; g < n; ++g, l += k) {
      for (std::size_t j = 0; j < k; ++j) l[j] += fused[g];
    }
    return;
  }
  // The per-β constants of this step's sample: β_j and log Z_d(β_j) side by side.
  std::array<double, kMaxGridPoints> log_z{};
  for (std::size_t j = 0; j < k; ++j) {
    log_z[j] = log_z_[j][static_cast<std::size_t>(state->action_dims - 1)];
  }
  const double* beta = beta_.data();
  const double* mean = state->source_out.data();
  for (std::size_t g = 0; g < n; ++g, l += k) {
    const double f = fused[g];
    const double a = mean[g];
    if (w == 1.0) {
      for (std::size_t j = 0; j < k; ++j) l[j] += f - (beta[j] * a + log_z[j]);
    } else {
      for (std::size_t j = 0; j < k; ++j) l[j] += f - w * (beta[j] * a + log_z[j]);
    }
  }
}

void AdaptiveRbiiEstimator::step(const StepFeatures& features, EstimatorState* state) const {
  const std::size_t n = features.size();
  const std::size_t k = beta_.size();
  TELOS_CHECK(state->belief.size() == n && state->joint.size() == n * k,
              "state reset for this estimator and goal count");
  double* l = state->joint.data();
  if (state->started && n > 1) {
    predict(config_.step_delta(n, features.time_s - state->last_time_s, features.action_valid),
            state);
  }
  add_evidence(features, state);
  // Normalise the joint (log and linear), then read the marginals off it.
  double* p = state->joint_prob.data();
  double m = kNegInf;
  for (std::size_t i = 0; i < n * k; ++i) m = std::max(m, l[i]);
  TELOS_CHECK(std::isfinite(m), "the joint posterior keeps finite mass");
  double sum = 0.0;
  for (std::size_t i = 0; i < n * k; ++i) {
    p[i] = std::exp(l[i] - m);
    sum += p[i];
  }
  const double log_total = m + std::log(sum);
  const double inv = 1.0 / sum;
  // One pass over the joint: normalise each goal's row, then add it to the goal's marginal and
  // to the β masses. A marginal too small for linear sums is summed in log space instead.
  const auto marginal = state->belief.mutable_log_values();
  std::array<double, kMaxGridPoints> mass{};
  double max_marginal = kNegInf;
  for (std::size_t g = 0; g < n; ++g) {
    double* lg = l + g * k;
    double* pg = p + g * k;
    double s = 0.0;
    for (std::size_t j = 0; j < k; ++j) {
      lg[j] -= log_total;
      pg[j] *= inv;
      s += pg[j];
      mass[j] += pg[j];
    }
    marginal[g] = s >= kSmallestLinear ? std::log(s) : log_sum_strided(lg, k, 1);
    max_marginal = marginal[g] > max_marginal ? marginal[g] : max_marginal;
  }
  state->belief.normalise_with_max(max_marginal);
  double mean = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    state->beta_mass[j] =
        mass[j] >= kSmallestLinear ? std::log(mass[j]) : log_sum_strided(l + j, n, k);
    mean += mass[j] * beta_[j];
  }
  state->beta_mean = mean;
  state->started = true;
  state->last_time_s = features.time_s;
  state->record_decision();
}

}  // namespace telos::models
