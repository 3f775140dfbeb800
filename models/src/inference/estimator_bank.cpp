#include "telos/models/inference/estimator_bank.hpp"

#include <array>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {
constexpr std::array<std::string_view, kEstimatorCount> kNames = {"amnesic", "memory", "rbii-1",
                                                                  "rbii-2", "rbii-2-adaptive"};
}  // namespace

std::string_view estimator_name(EstimatorKind kind) {
  return kNames[static_cast<std::size_t>(kind)];
}

std::optional<EstimatorKind> parse_estimator(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<EstimatorKind>(i);
  }
  return std::nullopt;
}

namespace {
const InferenceConfig& checked(const InferenceConfig& config) {
  config.validate(0);
  return config;
}
}  // namespace

EstimatorBank::EstimatorBank(const InferenceConfig& config)
    : config_(checked(config)),
      amnesic_(config.max_distance),
      memory_(config),
      rbii1_(make_rbii1(config)),
      rbii2_(make_rbii2(config)),
      rbii2_adaptive_(config) {}

const Estimator& EstimatorBank::estimator(EstimatorKind kind) const {
  switch (kind) {
    case EstimatorKind::kAmnesic:
      return amnesic_;
    case EstimatorKind::kMemory:
      return memory_;
    case EstimatorKind::kRbii1:
      return rbii1_;
    case EstimatorKind::kRbii2:
      return rbii2_;
    case EstimatorKind::kRbii2Adaptive:
      return rbii2_adaptive_;
  }
  TELOS_CHECK(false, "unknown estimator kind");
  return amnesic_;
}

BankState EstimatorBank::make_state(std::size_t n_goals) const {
  BankState state;
  reset(n_goals, &state);
  return state;
}

void EstimatorBank::reset(std::size_t n_goals, BankState* state) const {
  config_.validate(n_goals);
  state->features = StepFeatures{};
  state->features.resize(n_goals);
  for (const EstimatorKind k : kAllEstimators) {
    estimator(k).reset(n_goals, &state->estimators[static_cast<std::size_t>(k)]);
  }
}

void EstimatorBank::step(const InferenceInput& input, BankState* state) const {
  compute_step_features(input, config_.subspace, &state->features);
  amnesic_.step(state->features, &state->estimators[0]);
  memory_.step(state->features, &state->estimators[1]);
  rbii1_.step(state->features, &state->estimators[2]);
  rbii2_.step(state->features, &state->estimators[3]);
  rbii2_adaptive_.step(state->features, &state->estimators[4]);
}

}  // namespace telos::models
