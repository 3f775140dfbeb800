#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <string_view>

#include "telos/models/inference/angle_window.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/inference/transition.hpp"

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
  /// One source's part of the fusion of Eq. 4 (`RbiiEstimator`): the log-likelihoods shifted so
  /// that their largest entry is 0, added to `fused`, or written into it when the source is the
  /// `first` (a first source without an observation writes zeros). Returns false when the source
  /// contributes nothing. The default goes through `log_likelihood` (into `scratch`, or into
  /// `fused` when first) and `fuse_log_likelihood` / `shift_to_zero_max`; a source may override
  /// it with fewer passes that give the same bits. @pre as for `log_likelihood`, and
  /// `scratch.size() == fused.size() == features.size()`.
  virtual bool fuse(const StepFeatures& features, SourceState* state, std::span<double> scratch,
                    std::span<double> fused, bool first) const {
    if (first) {
      if (!log_likelihood(features, state, fused)) {
        std::fill(fused.begin(), fused.end(), 0.0);
        return false;
      }
      shift_to_zero_max(fused);
      return true;
    }
    if (!log_likelihood(features, state, scratch)) return false;
    return fuse_log_likelihood(scratch, fused);
  }
};

}  // namespace telos::models
