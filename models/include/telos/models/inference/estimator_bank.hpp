#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "telos/models/inference/adaptive_rbii_estimator.hpp"
#include "telos/models/inference/amnesic_estimator.hpp"
#include "telos/models/inference/estimator.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/inference_input.hpp"
#include "telos/models/inference/memory_estimator.hpp"
#include "telos/models/inference/rbii_estimator.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::models {

/// The paper's four estimators and RBII-2 with an online β (docs/model.md), in reporting order.
enum class EstimatorKind : std::uint8_t { kAmnesic, kMemory, kRbii1, kRbii2, kRbii2Adaptive };
inline constexpr std::size_t kEstimatorCount = 5;
inline constexpr std::array<EstimatorKind, kEstimatorCount> kAllEstimators = {
    EstimatorKind::kAmnesic, EstimatorKind::kMemory, EstimatorKind::kRbii1, EstimatorKind::kRbii2,
    EstimatorKind::kRbii2Adaptive};

/// "amnesic", "memory", "rbii-1", "rbii-2" or "rbii-2-adaptive".
[[nodiscard]] std::string_view estimator_name(EstimatorKind kind);
/// The estimator called `name`, or nothing.
[[nodiscard]] std::optional<EstimatorKind> parse_estimator(std::string_view name);

/// The mutable state of a bank: the shared step features and each estimator's state.
struct BankState {
  StepFeatures features;
  std::array<EstimatorState, kEstimatorCount> estimators;

  [[nodiscard]] const EstimatorState& operator[](EstimatorKind k) const {
    return estimators[static_cast<std::size_t>(k)];
  }
  [[nodiscard]] const Belief& belief(EstimatorKind k) const { return (*this)[k].belief; }
  [[nodiscard]] std::size_t map(EstimatorKind k) const { return (*this)[k].map; }
  [[nodiscard]] double confidence(EstimatorKind k) const { return (*this)[k].confidence; }

  friend bool operator==(const BankState&, const BankState&) = default;
};

/// All five estimators, configured by one `InferenceConfig`, run side by side on one shared
/// per-step input: the features are computed once per step and every estimator reads them.
/// Const once built; one bank can step many states on many threads.
class EstimatorBank {
 public:
  /// Throws `telos::InputError` for a parameter that is invalid whatever the goal count;
  /// `make_state` checks the rest for its goal count.
  explicit EstimatorBank(const InferenceConfig& config);

  /// A state for `n_goals` goals, before the first step. Throws `telos::InputError` when the
  /// configuration is invalid for that many goals.
  [[nodiscard]] BankState make_state(std::size_t n_goals) const;
  /// Puts `state` back before the first step for `n_goals` goals (reusing its storage).
  void reset(std::size_t n_goals, BankState* state) const;
  /// One inference step of all five estimators. Does not allocate.
  /// @pre `state` made for `input.goals.size()` goals; times strictly increase.
  void step(const InferenceInput& input, BankState* state) const;

  [[nodiscard]] const Estimator& estimator(EstimatorKind kind) const;
  [[nodiscard]] const InferenceConfig& config() const { return config_; }

 private:
  InferenceConfig config_;
  AmnesicEstimator amnesic_;
  MemoryEstimator memory_;
  RbiiEstimator rbii1_;
  RbiiEstimator rbii2_;
  AdaptiveRbiiEstimator rbii2_adaptive_;
};

}  // namespace telos::models
