#pragma once

#include "telos/models/inference/observation_source.hpp"

namespace telos::models {

/// Progress (docs/model.md, "Progress"): a Boltzmann likelihood of the step's own command whose
/// value is the rate at which it closes in on each goal along that goal's autonomy command,
/// `Q_g = |u_h| cos a(g)` (m/s on translation components), so
/// `log P(u_h | g) = β_p |u_h| cos a(g)`. Unlike the angle's moving average it weighs a command
/// by its speed and counts each command once: a step without an action sample has no
/// observation. A goal whose u_r vanishes (a(g) = π/2) gets 0, the uninformative middle.
class ProgressSource final : public ObservationSource {
 public:
  /// @pre progress_beta >= 0 and finite (s/m).
  explicit ProgressSource(double progress_beta);

  [[nodiscard]] std::string_view name() const override { return "progress"; }
  void reset(std::size_t n_goals, SourceState* state) const override;
  [[nodiscard]] bool log_likelihood(const StepFeatures& features, SourceState* state,
                                    std::span<double> out) const override;

  /// The log-likelihoods `β_p |u_h| cos a(g)` of `features` into `out`, or false when the step
  /// has no action sample. What `log_likelihood` computes; the fit's objective calls it too.
  /// @pre out.size() == features.size().
  [[nodiscard]] static bool values(const StepFeatures& features, double progress_beta,
                                   std::span<double> out);

 private:
  double beta_;
};

}  // namespace telos::models
