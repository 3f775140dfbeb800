#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "telos/models/inference/angle_window.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::models {

/// The mutable part of an observation source, kept in the estimator's state. A source without
/// history leaves it empty.
struct SourceState {
  AngleWindow window;  ///< the action source's moving average

  friend bool operator==(const SourceState&, const SourceState&) = default;
};

/// One observation source θ^i of Algorithm 1: given the step's features it yields
/// `log P(θ_t^i | g)` for every goal, up to a constant (constants cancel in the update). Sources
/// are const; their history lives in a `SourceState`. Any number of them fuse by product.
class ObservationSource {
 public:
  virtual ~ObservationSource() = default;

  /// A short name, e.g. "proximity".
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Sizes `state` for `n_goals` goals and clears its history.
  virtual void reset(std::size_t n_goals, SourceState* state) const = 0;
  /// Writes the log-likelihoods into `out` and returns true, or returns false when the source
  /// has no observation at this step (it then contributes nothing). Values are finite or
  /// `-inf`, never NaN or `+inf`. Must not allocate once `state` is sized.
  /// @pre `out.size() == features.size()`; `state` was reset for that many goals.
  [[nodiscard]] virtual bool log_likelihood(const StepFeatures& features, SourceState* state,
                                            std::span<double> out) const = 0;
};

}  // namespace telos::models
