#include "telos/models/inference/memory_estimator.hpp"

#include <limits>

#include "telos/core/check.hpp"

namespace telos::models {

MemoryEstimator::MemoryEstimator(const InferenceConfig& config)
    : cost_scale_(config.memory_cost_scale), config_(config) {}

void MemoryEstimator::reset(std::size_t n_goals, EstimatorState* state) const {
  state->belief.resize(n_goals);
  state->log_prior.resize(n_goals);
  log_prior(config_, state->log_prior);
  state->belief.assign_log(state->log_prior);
  state->memory = PathMemory{};
  state->memory.start_distance.assign(n_goals, 0.0);
  state->record_decision();
  state->started = false;
}

void MemoryEstimator::step(const StepFeatures& features, EstimatorState* state) const {
  const std::size_t n = features.size();
  PathMemory& m = state->memory;
  TELOS_CHECK(state->belief.size() == n && m.start_distance.size() == n,
              "state sized for the goals");
  if (!state->started) {
    m.start = features.position;
    m.previous = features.position;
    m.path_length = 0.0;
    for (std::size_t g = 0; g < n; ++g) m.start_distance[g] = features.distance[g];
    state->started = true;
  } else {
    m.path_length += (features.position - m.previous).norm();
    m.previous = features.position;
  }
  // log score(g) + λ L_t = λ (|p_s − p_g| − |p_t − p_g|) + log P(g).
  const auto l = state->belief.mutable_log_values();
  double max_log = -std::numeric_limits<double>::infinity();
  for (std::size_t g = 0; g < n; ++g) {
    l[g] = cost_scale_ * (m.start_distance[g] - features.distance[g]) + state->log_prior[g];
    max_log = l[g] > max_log ? l[g] : max_log;
  }
  state->belief.normalise_with_max(max_log);
  state->record_decision();
}

}  // namespace telos::models
