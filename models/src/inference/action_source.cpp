#include "telos/models/inference/action_source.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

std::size_t expected_window_samples(double window_s, double rate_hz) {
  TELOS_CHECK(window_s > 0.0 && rate_hz > 0.0, "positive window and rate");
  return static_cast<std::size_t>(std::ceil(window_s * rate_hz)) + 2;
}

ActionSource::ActionSource(double beta, double window_s, std::size_t expected_samples,
                           double idle_weight)
    : beta_(beta),
      window_s_(window_s),
      idle_weight_(idle_weight),
      expected_samples_(expected_samples) {
  TELOS_CHECK(std::isfinite(beta) && beta >= 0.0, "beta >= 0");
  TELOS_CHECK(idle_weight >= 0.0 && idle_weight <= 1.0, "idle weight in [0, 1]");
  TELOS_CHECK(std::isfinite(window_s) && window_s > 0.0, "window > 0");
  TELOS_CHECK(expected_samples >= 1, "room for one sample");
}

void ActionSource::reset(std::size_t n_goals, SourceState* state) const {
  state->window.reset(n_goals, expected_samples_);
}

bool ActionSource::log_likelihood(const StepFeatures& features, SourceState* state,
                                  std::span<double> out) const {
  TELOS_CHECK(out.size() == features.size(), "one output per goal");
  if (!update_mean(features, window_s_, &state->window, out)) return false;
  const double w = features.action_valid ? 1.0 : idle_weight_;
  if (w == 0.0) return false;
  const double scale = action_scale(w, beta_);
  for (double& v : out) v *= scale;
  return true;
}

}  // namespace telos::models
