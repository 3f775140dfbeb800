#pragma once

#include <cstdint>

#include "telos/core/clock.hpp"
#include "telos/core/eigen.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/operator/command_model_state.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/hesitation.hpp"
#include "telos/models/operator/operator_params.hpp"

namespace telos::models {

/// The `submovement` operator model's commands (docs/operator.md): a reach as a sequence of
/// discrete minimum-jerk submovements separated by reaction gaps.
///
/// When no submovement is in progress and the gap has passed, it plans one from the wanted
/// displacement D (the operator's error in the active mode's subspace, rotation weighted by
/// `rotation_length_scale_m`): the k-th since the goal changed aims at f·D for k < N − 1
/// (f = `primary_fraction`, N = `submovement_count`) and at D from then on, each component plus
/// N(0, (c |f D|)²) (c = `aim_noise_fraction`: error grows with the distance moved). It lasts
/// T = `submovement_base_s` + `submovement_per_bit_s` · log2(1 + |A| / `ready_position_m`) and
/// commands the minimum-jerk velocity v(s) = A / T · 30 s² (1 − s)², s = t / T, as fractions of
/// full speed. Where that would push an axis past full deflection the stick is held at the rim,
/// and the profile is scaled up by the gain g >= 1 with which Σ dt · min(g v, rim) still covers
/// A (people push a gamepad's stick to its rim and hold it); when even the rim all along
/// could not cover A in T, T is stretched to 1.2 × the time at the rim. A gap of
/// `submovement_gap_s` follows, after which a corrective submovement is planned from what the
/// operator then sees.
class SubmovementGenerator {
 public:
  /// @pre `params` validated.
  SubmovementGenerator(const OperatorParams& params, const Clock& clock);

  /// This tick's command in `mode` (one entry per component of its subspace, |c| <= 1) toward
  /// the wanted displacement `error` ([m; rad]); plans from it when a new submovement starts
  /// (drawing its aim error from `rng`). `hesitation` reduces a plan to one axis when asked to.
  [[nodiscard]] SmallVec command(ControlMode mode, const Twist& error,
                                 const InterfaceSpeeds& speeds, const Hesitation& hesitation,
                                 CommandModelState* state, RandomStream& rng) const;
  /// Forgets the submovement in progress and the count (a new goal).
  static void reset(CommandModelState* state);
  /// Aborts the submovement in progress without a gap (an idle bout, a mode switch).
  static void interrupt(CommandModelState* state);

 private:
  // The gain g >= 1 with which min(g · minimum-jerk profile, rim) still covers the planned
  // displacement over `ticks` (1 when the profile stays below the rim).
  [[nodiscard]] double rim_gain(std::int64_t ticks, double rim) const;
  bool plan(ControlMode mode, const Twist& error, const InterfaceSpeeds& speeds,
            const Hesitation& hesitation, CommandModelState* state, RandomStream& rng) const;

  OperatorParams params_;
  Clock clock_;
};

}  // namespace telos::models
