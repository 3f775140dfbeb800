#pragma once

#include <memory>
#include <string>
#include <vector>

#include "telos/models/inference/estimator.hpp"
#include "telos/models/inference/inference_config.hpp"

namespace telos::models {

class ActionSource;
class ProximitySource;

/// Recursive Bayesian intent inference (Algorithm 1, docs/model.md) over any number of observation
/// sources fused by product. `make_rbii1` and `make_rbii2` build the paper's two variants.
/// A step without an action sample runs the transition at `InferenceConfig::idle_switch_scale`.
class RbiiEstimator final : public Estimator {
 public:
  /// An estimator called `name` with transition Δ and prior from `config`, over `sources`.
  /// @pre config validated; sources non-null.
  RbiiEstimator(std::string name, const InferenceConfig& config,
                std::vector<std::unique_ptr<const ObservationSource>> sources);

  [[nodiscard]] std::string_view name() const override { return name_; }
  void reset(std::size_t n_goals, EstimatorState* state) const override;
  void step(const StepFeatures& features, EstimatorState* state) const override;

  [[nodiscard]] std::size_t source_count() const { return sources_.size(); }
  [[nodiscard]] const ObservationSource& source(std::size_t i) const { return *sources_[i]; }

 private:
  // The step of the paper's RBII-2 (proximity, then action, nothing else): the same bits as the
  // general step, without its loop over sources. False, with nothing changed, when the
  // proximity is not in scaled form at this step (the general step then runs).
  [[gnu::always_inline]] bool step_proximity_action(const StepFeatures& features,
                                                    EstimatorState* state) const;

  std::string name_;
  InferenceConfig config_;
  std::vector<std::unique_ptr<const ObservationSource>> sources_;
  // Set when the sources are exactly a proximity and then an action source.
  const ProximitySource* proximity_ = nullptr;
  const ActionSource* action_ = nullptr;
};

/// RBII-1: proximity only (κ from `config`).
[[nodiscard]] RbiiEstimator make_rbii1(const InferenceConfig& config);
/// RBII-2: proximity and Boltzmann-rational action (κ, β, window, rate from `config`).
[[nodiscard]] RbiiEstimator make_rbii2(const InferenceConfig& config);

}  // namespace telos::models
