#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "telos/core/check.hpp"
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

/// What `ObservationSource::observe_scaled` found at a step.
enum class ScaledObservation : std::uint8_t {
  kNone,     ///< no observation: the source contributes nothing (its history did advance)
  kScaled,   ///< the log-likelihoods are the `ScaledTerm` written (its history did advance)
  kGeneral,  ///< not in scaled form at this step: nothing changed; use `fuse`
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
  /// The step's log-likelihoods as a `ScaledTerm` (`scale · x(g)`, x in `scratch` or in the
  /// features), advancing the source's history as `log_likelihood` does; or `kNone` when the
  /// source has no observation; or, without touching `state`, `kGeneral` when its values are
  /// not of that form at this step. The default is `kGeneral`. `term->x` stays valid until
  /// `scratch` or `features` change. @pre as for `log_likelihood`, `scratch.size() ==
  /// features.size()`.
  [[nodiscard]] virtual ScaledObservation observe_scaled(const StepFeatures& /*features*/,
                                                         SourceState* /*state*/,
                                                         std::span<double> /*scratch*/,
                                                         ScaledTerm* /*term*/) const {
    return ScaledObservation::kGeneral;
  }
  /// One source's part of the fusion of Eq. 4 (`RbiiEstimator`): the log-likelihoods shifted so
  /// that their largest entry is 0, added to `fused`, or written into it when the source is the
  /// `first` (a first source without an observation writes zeros). Returns false when the source
  /// contributes nothing. Goes through `observe_scaled` and `fuse_scaled` (the largest entry of
  /// `scale · x` is `scale · x_min`), or, for `kGeneral`, through `log_likelihood` (into
  /// `scratch`, or into `fused` when first) and `fuse_log_likelihood` / `shift_to_zero_max`.
  /// @pre as for `log_likelihood`, and `scratch.size() == fused.size() == features.size()`.
  bool fuse(const StepFeatures& features, SourceState* state, std::span<double> scratch,
            std::span<double> fused, bool first) const {
    ScaledTerm term;
    switch (observe_scaled(features, state, scratch, &term)) {
      case ScaledObservation::kScaled:
        TELOS_CHECK(term.x.size() == fused.size(), "one output per goal");
        fuse_scaled(term.x, term.x_min, term.scale, fused, first);
        return true;
      case ScaledObservation::kNone:
        if (first) std::fill(fused.begin(), fused.end(), 0.0);
        return false;
      case ScaledObservation::kGeneral:
        break;
    }
    return fuse_general(features, state, scratch, fused, first);
  }
  /// `fuse` through `log_likelihood` alone, whatever `observe_scaled` gives: the general form
  /// that the scaled one equals bit for bit.
  bool fuse_general(const StepFeatures& features, SourceState* state, std::span<double> scratch,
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
