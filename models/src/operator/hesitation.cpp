#include "telos/models/operator/hesitation.hpp"

#include <algorithm>
#include <cmath>

namespace telos::models {

Hesitation::Hesitation(const OperatorParams& params, const Clock& clock)
    : start_probability_(1.0 - std::exp(-params.idle_rate_per_s * clock.dt())),
      log_median_s_(std::log(params.idle_median_s)),
      log_sd_(params.idle_log_sd),
      dt_s_(clock.dt()),
      one_axis_(params.one_axis_at_a_time != 0.0) {}

bool Hesitation::idle(CommandModelState* state, RandomStream& rng) const {
  if (state->idle_left > 0) {
    --state->idle_left;
    return true;
  }
  if (start_probability_ <= 0.0) return false;
  if (rng.uniform() >= start_probability_) return false;
  const double length_s = std::exp(log_median_s_ + log_sd_ * rng.normal());
  const auto ticks = std::max<std::int64_t>(1, std::llround(std::min(length_s, 1e6) / dt_s_));
  state->idle_left = ticks - 1;
  return true;
}

void Hesitation::one_axis(SmallVec* command) const {
  if (!one_axis_ || command->size() < 2) return;
  Eigen::Index best = 0;
  for (Eigen::Index i = 1; i < command->size(); ++i) {
    if (std::abs((*command)[i]) > std::abs((*command)[best])) best = i;
  }
  for (Eigen::Index i = 0; i < command->size(); ++i) {
    if (i != best) (*command)[i] = 0.0;
  }
}

}  // namespace telos::models
