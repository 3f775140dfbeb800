#include "telos/models/inference/adaptive_rbii_estimator.hpp"

#include <algorithm>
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

// log Z_d(β) relative to the uniform angle density of d compared components (a constant that
// is the same for every β cancels). Simpson's rule on 2048 intervals: β·h <= 0.03 on the grid.
double log_normaliser_of(double beta, int dims) {
  if (dims == 1) return std::log(0.5 * (1.0 + std::exp(-beta * std::numbers::pi)));
  constexpr int kIntervals = 2048;
  const double h = std::numbers::pi / kIntervals;
  double weighted = 0.0;
  double plain = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double a = h * i;
    const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    const double s = std::pow(std::sin(a), dims - 2);
    weighted += w * std::exp(-beta * a) * s;
    plain += w * s;
  }
  return std::log(weighted / plain);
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
  for (std::size_t g = 0; g < n_goals; ++g) {
    for (std::size_t j = 0; j < k; ++j)
      state->joint[g * k + j] = state->log_prior[g] + state->beta_mass[j];
  }
  double mean = 0.0;
  for (const double b : beta_) mean += b;
  state->beta_mean = mean / static_cast<double>(k);
  state->action_dims = 0;
  state->started = false;
  state->last_time_s = 0.0;
  const auto decision = state->belief.decide();
  state->map = decision.map;
  state->confidence = decision.confidence;
}

void AdaptiveRbiiEstimator::predict(double delta, EstimatorState* state) const {
  if (delta <= 0.0) return;
  // Goals change as in RBII within each β: P̄(g, k) = a P(g, k) + c P(k), with
  // a = 1 − Δ n/(n−1) and c = Δ/(n−1) (Eq. 10 applied to the joint).
  const std::size_t n = state->belief.size();
  const std::size_t k = beta_.size();
  const double nd = static_cast<double>(n);
  const double a = std::max(0.0, 1.0 - delta * nd / (nd - 1.0));
  const double log_a = a > 0.0 ? std::log(a) : kNegInf;
  const double log_c = std::log(delta / (nd - 1.0));
  double* l = state->joint.data();
  for (std::size_t g = 0; g < n; ++g) {
    for (std::size_t j = 0; j < k; ++j) {
      l[g * k + j] = log_add_exp(log_a + l[g * k + j], log_c + state->beta_mass[j]);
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
  double* l = state->joint.data();
  for (std::size_t g = 0; g < n; ++g) {
    for (std::size_t j = 0; j < k; ++j) {
      double v = state->fused[g];
      if (has && state->action_dims > 0) {
        v -= beta_[j] * state->source_out[g] +
             log_z_[j][static_cast<std::size_t>(state->action_dims - 1)];
      }
      l[g * k + j] += v;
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
    predict(config_.step_delta(n, features.time_s - state->last_time_s), state);
  }
  add_evidence(features, state);
  // Normalise the joint, then read the marginals off it.
  const double total = log_sum_strided(l, n * k, 1);
  TELOS_CHECK(std::isfinite(total), "the joint posterior keeps finite mass");
  for (std::size_t i = 0; i < n * k; ++i) l[i] -= total;
  const auto marginal = state->belief.mutable_log_values();
  for (std::size_t g = 0; g < n; ++g) marginal[g] = log_sum_strided(l + g * k, k, 1);
  state->belief.normalise();
  double mean = 0.0;
  for (std::size_t j = 0; j < k; ++j) {
    state->beta_mass[j] = log_sum_strided(l + j, n, k);
    mean += std::exp(state->beta_mass[j]) * beta_[j];
  }
  state->beta_mean = mean;
  state->started = true;
  state->last_time_s = features.time_s;
  const auto decision = state->belief.decide();
  state->map = decision.map;
  state->confidence = decision.confidence;
}

}  // namespace telos::models
