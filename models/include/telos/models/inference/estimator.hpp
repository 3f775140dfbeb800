#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/observation_source.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::models {

/// The path memory of the memory-based estimator (docs/model.md, "Baselines").
struct PathMemory {
  Vec3 start = Vec3::Zero();           ///< p_s, the position at the first step (m)
  Vec3 previous = Vec3::Zero();        ///< the position at the last step (m)
  double path_length = 0.0;            ///< L_t (m)
  std::vector<double> start_distance;  ///< |p_s − p_g| per goal (m)

  friend bool operator==(const PathMemory&, const PathMemory&) = default;
};

/// Everything an estimator changes while it runs; copyable, so it can live in a kernel context.
/// Each estimator uses the parts it needs. Sized by `Estimator::reset`; a step never allocates.
struct EstimatorState {
  Belief belief;                      ///< the estimate after the last step
  std::size_t map = 0;                ///< `belief.map_index()` after the last step
  double confidence = 0.0;            ///< `belief.confidence()` after the last step
  bool started = false;               ///< false until the first step (Algorithm 1's initialisation)
  double last_time_s = 0.0;           ///< the time of the last step (s), for a step's own Δt
  std::vector<double> log_prior;      ///< log P(g_0)
  std::vector<SourceState> sources;   ///< one per observation source (RBII)
  std::vector<double> fused;          ///< scratch: the fused log-likelihoods of a step
  std::vector<double> source_out;     ///< scratch: one source's log-likelihoods
  TransitionCoefficients transition;  ///< RBII: the prediction's coefficients for the last Δ
  PathMemory memory;                  ///< memory-based only
  std::vector<double> joint;          ///< rbii-2-adaptive: log P(g, β_k), goal-major (n × K)
  std::vector<double> joint_prob;     ///< rbii-2-adaptive: P(g, β_k), the same in linear space
  std::vector<double> beta_mass;      ///< rbii-2-adaptive scratch: log P(β_k), one per grid point
  int action_dims = 0;                ///< rbii-2-adaptive: dimension of the last action sample
  double beta_mean = 0.0;             ///< rbii-2-adaptive: posterior mean of β (1/rad)

  friend bool operator==(const EstimatorState&, const EstimatorState&) = default;

  /// Caches the belief's decision (docs/model.md: MAP, ties to the lowest index, and confidence)
  /// in `map` and `confidence`; every estimator calls it after changing `belief`.
  void record_decision() {
    const Belief::Decision d = belief.decide();
    map = d.map;
    confidence = d.confidence;
  }
};

/// An intent estimator: a const object that turns each step's features into a belief over goals.
/// All four (amnesic, memory, rbii-1, rbii-2) share this interface and run side by side on the
/// same `StepFeatures`.
class Estimator {
 public:
  virtual ~Estimator() = default;

  /// The estimator's name as written in outputs: "amnesic", "memory", "rbii-1", "rbii-2".
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// False for the amnesic baseline, whose scores are no distribution (no log-loss, docs/model.md).
  [[nodiscard]] virtual bool probabilistic() const { return true; }
  /// Sizes `state` for `n_goals` goals and puts it before the first step (uniform belief).
  /// @pre n_goals >= 1, and the estimator's configuration was validated for n_goals.
  virtual void reset(std::size_t n_goals, EstimatorState* state) const = 0;
  /// One inference step: updates the belief, MAP and confidence. Never allocates once reset.
  /// @pre `state` was reset for `features.size()` goals; step times strictly increase.
  virtual void step(const StepFeatures& features, EstimatorState* state) const = 0;
};

}  // namespace telos::models
