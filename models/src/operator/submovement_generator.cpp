#include "telos/models/operator/submovement_generator.hpp"

#include <algorithm>
#include <cmath>

namespace telos::models {

SubmovementGenerator::SubmovementGenerator(const OperatorParams& params, const Clock& clock)
    : params_(params), clock_(clock) {}

void SubmovementGenerator::reset(CommandModelState* state) {
  interrupt(state);
  state->gap_left = 0;
  state->submovements = 0;
}

void SubmovementGenerator::interrupt(CommandModelState* state) {
  state->submovement_ticks = 0;
  state->submovement_tick = 0;
}

bool SubmovementGenerator::plan(ControlMode mode, const Twist& error, const InterfaceSpeeds& speeds,
                                const Hesitation& hesitation, CommandModelState* state,
                                RandomStream& rng) const {
  const TwistMask mask = twist_mask(mode);
  const double scale = params_.rotation_length_scale_m;
  // The error in the mode's subspace, in metres (rotation weighted), reduced to one axis on ask.
  SmallVec d(subspace_dimension(mode));
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (mask[static_cast<std::size_t>(i)]) d[k++] = i < 3 ? error[i] : scale * error[i];
  }
  hesitation.one_axis(&d);
  if (d.isZero(0.0)) return false;
  const int n = state->submovements;
  const bool final = n + 1 >= static_cast<int>(params_.submovement_count);
  SmallVec aim = (final ? 1.0 : params_.primary_fraction) * d;
  const double sd = params_.aim_noise_fraction * aim.norm();
  if (sd > 0.0) {
    for (Eigen::Index i = 0; i < aim.size(); ++i) {
      if (aim[i] != 0.0 || !hesitation.one_axis_enabled()) aim[i] += sd * rng.normal();
    }
  }
  const double size = aim.norm();
  double duration_s =
      params_.submovement_base_s +
      params_.submovement_per_bit_s * std::log2(1.0 + size / params_.ready_position_m);
  state->amplitude.setZero();
  SmallVec peak(aim.size());  // the peak command, 1.875 A / T, as fractions of full speed
  k = 0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    state->amplitude[i] = i < 3 ? aim[k] : aim[k] / scale;
    const double full = i < 3 ? speeds.max_linear : speeds.max_angular;
    peak[k++] = 1.875 * state->amplitude[i] / (full * duration_s);
  }
  // A movement too fast for the stick is stretched until its peak reaches the rim.
  duration_s *= std::max(1.0, peak.norm());
  state->submovement_mode = mode;
  state->submovement_tick = 0;
  state->submovement_ticks = std::max<std::int64_t>(2, clock_.ticks(duration_s));
  state->submovements = n + 1;
  return true;
}

SmallVec SubmovementGenerator::command(ControlMode mode, const Twist& error,
                                       const InterfaceSpeeds& speeds, const Hesitation& hesitation,
                                       CommandModelState* state, RandomStream& rng) const {
  SmallVec c = SmallVec::Zero(subspace_dimension(mode));
  if (state->submovement_ticks > 0 && state->submovement_mode != mode) interrupt(state);
  if (state->submovement_ticks == 0) {
    if (state->gap_left > 0) {
      --state->gap_left;
      return c;
    }
    if (!plan(mode, error, speeds, hesitation, state, rng)) return c;
  }
  const auto ticks = static_cast<double>(state->submovement_ticks);
  const double duration_s = ticks * clock_.dt();
  const double s = (static_cast<double>(state->submovement_tick) + 0.5) / ticks;
  const double profile = 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration_s;
  const TwistMask mask = twist_mask(mode);
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    const double full = i < 3 ? speeds.max_linear : speeds.max_angular;
    c[k++] = profile * state->amplitude[i] / full;
  }
  const double norm = c.norm();
  if (norm > 1.0) c /= norm;  // rounding past the rim: full deflection, keeping the direction
  if (++state->submovement_tick >= state->submovement_ticks) {
    interrupt(state);
    state->gap_left = clock_.ticks(params_.submovement_gap_s);
  }
  return c;
}

}  // namespace telos::models
