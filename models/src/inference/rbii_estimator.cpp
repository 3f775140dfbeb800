#include "telos/models/inference/rbii_estimator.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <utility>

#include "telos/core/check.hpp"
#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/progress_source.hpp"
#include "telos/models/inference/proximity_source.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {

RbiiEstimator::RbiiEstimator(std::string name, const InferenceConfig& config,
                             std::vector<std::unique_ptr<const ObservationSource>> sources)
    : name_(std::move(name)), config_(config), sources_(std::move(sources)) {
  for (const auto& s : sources_) TELOS_CHECK(s != nullptr, "a null observation source");
  if (sources_.size() == 2) {
    proximity_ = dynamic_cast<const ProximitySource*>(sources_[0].get());
    action_ = dynamic_cast<const ActionSource*>(sources_[1].get());
    if (proximity_ == nullptr || action_ == nullptr) {
      proximity_ = nullptr;
      action_ = nullptr;
    }
  }
}

void RbiiEstimator::reset(std::size_t n_goals, EstimatorState* state) const {
  state->belief.resize(n_goals);
  state->log_prior.resize(n_goals);
  log_prior(config_, state->log_prior);
  state->belief.assign_log(state->log_prior);
  state->sources.resize(sources_.size());
  for (std::size_t i = 0; i < sources_.size(); ++i) sources_[i]->reset(n_goals, &state->sources[i]);
  state->fused.assign(n_goals, 0.0);
  state->source_out.assign(n_goals, 0.0);
  state->transition = TransitionCoefficients{};
  state->record_decision();
  state->started = false;
  state->last_time_s = 0.0;
}

inline bool RbiiEstimator::step_proximity_action(const StepFeatures& features,
                                                 EstimatorState* state) const {
  std::array<ScaledTerm, 2> terms;
  if (proximity_->observe_scaled(features, &state->sources[0], state->fused, &terms[0]) !=
      ScaledObservation::kScaled) {
    return false;  // proximity has no state: nothing changed
  }
  const bool act = action_->observe_scaled(features, &state->sources[1], state->source_out,
                                           &terms[1]) == ScaledObservation::kScaled;
  fuse_scaled_terms(std::span<const ScaledTerm>(terms.data(), act ? 2 : 1), state->fused);
  rbii_update(state->fused, state->transition, state->log_prior, !state->started, &state->belief);
  return true;
}

void RbiiEstimator::step(const StepFeatures& features, EstimatorState* state) const {
  const std::size_t n = features.size();
  TELOS_CHECK(state->belief.size() == n && state->fused.size() == n &&
                  state->source_out.size() == n && state->sources.size() == sources_.size(),
              "state reset for this estimator and goal count");
  const double delta = state->started ? config_.step_delta(n, features.time_s - state->last_time_s,
                                                           features.action_valid)
                                      : 0.0;
  state->transition.update(delta, n);
  if (action_ == nullptr || !step_proximity_action(features, state)) {
    // Every source fuses into `fused` in turn; the first writes it (0 + x is x).
    if (sources_.empty()) std::fill(state->fused.begin(), state->fused.end(), 0.0);
    for (std::size_t i = 0; i < sources_.size(); ++i) {
      sources_[i]->fuse(features, &state->sources[i], state->source_out, state->fused, i == 0);
    }
    rbii_update(state->fused, state->transition, state->log_prior, !state->started, &state->belief);
  }
  state->started = true;
  state->last_time_s = features.time_s;
  state->record_decision();
}

RbiiEstimator make_rbii1(const InferenceConfig& config) {
  std::vector<std::unique_ptr<const ObservationSource>> sources;
  sources.push_back(std::make_unique<ProximitySource>(config.kappa));
  return RbiiEstimator("rbii-1", config, std::move(sources));
}

RbiiEstimator make_rbii2(const InferenceConfig& config) {
  std::vector<std::unique_ptr<const ObservationSource>> sources;
  sources.push_back(std::make_unique<ProximitySource>(config.kappa));
  sources.push_back(std::make_unique<ActionSource>(
      config.beta, config.window_s, expected_window_samples(config.window_s, config.rate_hz),
      config.idle_action_weight));
  // Off (no source at all, so the paper's arithmetic) unless β_p is set.
  if (config.progress_beta > 0.0) {
    sources.push_back(std::make_unique<ProgressSource>(config.progress_beta));
  }
  return RbiiEstimator("rbii-2", config, std::move(sources));
}

}  // namespace telos::models
