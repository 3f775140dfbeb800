#pragma once

#include <cstddef>

#include "telos/models/inference/observation_source.hpp"

namespace telos::models {

/// Boltzmann-rational action (Eq. 7, docs/model.md): `log P(u_h | g) = −β ā(g)`, ā the mean of the
/// valid angle samples of the last `window_s` seconds. No sample in the window: no observation.
/// At a step without a sample of its own the observation is weighted by `idle_weight` w:
/// `−w β ā(g)` (w = 1: the paper's reading; w = 0: an idle step is no action evidence).
class ActionSource final : public ObservationSource {
 public:
  /// `expected_samples` sizes the window so that a step never allocates at that rate (e.g.
  /// ceil(W · rate_hz) + 2). @pre beta >= 0, window_s > 0, both finite; idle_weight in [0, 1].
  ActionSource(double beta, double window_s, std::size_t expected_samples,
               double idle_weight = 1.0);

  [[nodiscard]] std::string_view name() const override { return "action"; }
  void reset(std::size_t n_goals, SourceState* state) const override;
  [[nodiscard]] bool log_likelihood(const StepFeatures& features, SourceState* state,
                                    std::span<double> out) const override;
  /// `−w β ā(g)` as the scaled term (−w β, ā) with ā in `scratch`, or `kNone` (an empty
  /// window, or w = 0); never `kGeneral`.
  [[nodiscard]] ScaledObservation observe_scaled(const StepFeatures& features, SourceState* state,
                                                 std::span<double> scratch,
                                                 ScaledTerm* term) const override;

  /// Advances the window by one step and writes ā(g) into `mean_out` (and min_g ā(g) into
  /// `*min_out` when given); false when the window is empty. The β-free half of
  /// `log_likelihood`, shared with β fitting.
  [[gnu::always_inline]] static bool update_mean(const StepFeatures& features, double window_s,
                                                 AngleWindow* window, std::span<double> mean_out,
                                                 double* min_out = nullptr) {
    double lowest = 0.0;
    const std::span<const double> sample =
        features.action_valid ? std::span<const double>(features.angle) : std::span<const double>();
    if (!window->advance(features.time_s, window_s, sample, mean_out, &lowest)) return false;
    if (min_out != nullptr) *min_out = lowest;
    return true;
  }
  /// The scale of `log P(u_h | g) = scale · ā(g)` at a step whose observation has weight `w`
  /// (1 with a sample of its own, else the idle weight): −β, or −w β when w ≠ 1.
  static double action_scale(double w, double beta) { return w == 1.0 ? -beta : -w * beta; }

 private:
  double beta_;
  double window_s_;
  double idle_weight_;
  std::size_t expected_samples_;
};

/// The window capacity that covers `window_s` at `rate_hz` without growing.
[[nodiscard]] std::size_t expected_window_samples(double window_s, double rate_hz);

// Inline: RBII-2's step calls it through a pointer to this final class, on its hot path.
[[gnu::always_inline]] inline ScaledObservation ActionSource::observe_scaled(
    const StepFeatures& features, SourceState* state, std::span<double> scratch,
    ScaledTerm* term) const {
  TELOS_CHECK(scratch.size() == features.size(), "one output per goal");
  double lowest = 0.0;
  const bool has = update_mean(features, window_s_, &state->window, scratch, &lowest);
  const double w = features.action_valid ? 1.0 : idle_weight_;
  if (!has || w == 0.0) return ScaledObservation::kNone;
  // The means are finite and in [0, π], the scale finite and <= 0 (β >= 0).
  *term = ScaledTerm{scratch, lowest, action_scale(w, beta_)};
  return ScaledObservation::kScaled;
}

}  // namespace telos::models
