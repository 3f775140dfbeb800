#include "telos/models/operator/submovement_generator.hpp"

#include <algorithm>
#include <cmath>

namespace telos::models {

namespace {

// The minimum-jerk speed profile of a unit movement in unit time: 30 s² (1 − s)².
double minimum_jerk(double s) { return 30.0 * s * s * (1.0 - s) * (1.0 - s); }

}  // namespace

double SubmovementGenerator::rim_gain(std::int64_t ticks, double rim) const {
  // Σ_j dt · min(g · p(s_j) / T, rim) = 1: the held-at-the-rim profile still covers A.
  const double duration_s = static_cast<double>(ticks) * clock_.dt();
  auto covered = [&](double gain) {
    double sum = 0.0;
    for (std::int64_t j = 0; j < ticks; ++j) {
      const double s = (static_cast<double>(j) + 0.5) / static_cast<double>(ticks);
      sum += std::min(gain * minimum_jerk(s) / duration_s, rim) * clock_.dt();
    }
    return sum;
  };
  if (covered(1.0) >= 1.0 - 1e-12) return 1.0;
  double lo = 1.0;
  double hi = 2.0;
  while (covered(hi) < 1.0 && hi < 1e6) hi *= 2.0;
  for (int iteration = 0; iteration < 30; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (covered(mid) < 1.0 ? lo : hi) = mid;
  }
  return hi;
}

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
  double widest = 0.0;  // the largest |A_i| / full_i: the rim is reached at 1 / widest
  k = 0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    state->amplitude[i] = i < 3 ? aim[k] : aim[k] / scale;
    const double full = i < 3 ? speeds.max_linear : speeds.max_angular;
    widest = std::max(widest, std::abs(state->amplitude[i]) / full);
    ++k;
  }
  const double rim = widest > 0.0 ? 1.0 / widest : INFINITY;
  // Even at the rim all along it could not cover A: stretched so it spends ~5/6 of it there.
  duration_s = std::max(duration_s, 1.2 / rim);
  state->submovement_ticks = std::max<std::int64_t>(2, clock_.ticks(duration_s));
  state->submovement_gain = rim_gain(state->submovement_ticks, rim);
  state->submovement_mode = mode;
  state->submovement_tick = 0;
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
  const TwistMask mask = twist_mask(mode);
  double widest = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    widest = std::max(
        widest, std::abs(state->amplitude[i]) / (i < 3 ? speeds.max_linear : speeds.max_angular));
  }
  // The profile's share of A per second, held at the rim (1 / widest) when it would pass it.
  const double rate = std::min(state->submovement_gain * minimum_jerk(s) / duration_s,
                               widest > 0.0 ? 1.0 / widest : INFINITY);
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    const double full = i < 3 ? speeds.max_linear : speeds.max_angular;
    c[k++] = std::clamp(rate * state->amplitude[i] / full, -1.0, 1.0);
  }
  if (++state->submovement_tick >= state->submovement_ticks) {
    interrupt(state);
    state->gap_left = clock_.ticks(params_.submovement_gap_s);
  }
  return c;
}

}  // namespace telos::models
