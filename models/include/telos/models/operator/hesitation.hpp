#pragma once

#include "telos/core/clock.hpp"
#include "telos/core/eigen.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/operator/command_model_state.hpp"
#include "telos/models/operator/operator_params.hpp"

namespace telos::models {

/// Hesitation, for every operator model (docs/operator.md): idle bouts and, on the joystick, one
/// axis at a time. While moving, a bout starts at a tick with probability 1 − exp(−λ dt)
/// (λ = `idle_rate_per_s`) and lasts max(1, round(L / dt)) ticks, L log-normal with median
/// `idle_median_s` and log-s.d. `idle_log_sd`; the hand holds the stick still meanwhile. The idle
/// fraction of moving time is then close to λ m / (1 + λ m), m = median · exp(log_sd² / 2) the
/// mean bout length.
class Hesitation {
 public:
  /// @pre `params` validated.
  Hesitation(const OperatorParams& params, const Clock& clock);

  /// True when this tick is idle (a bout in progress, or one starting now). Draws from `rng` only
  /// when λ > 0, so an operator without hesitation draws exactly what it did before.
  [[nodiscard]] bool idle(CommandModelState* state, RandomStream& rng) const;
  /// Ends any bout in progress (a new goal, a mode switch).
  static void reset(CommandModelState* state) { state->idle_left = 0; }
  /// With `one_axis_at_a_time`, keeps only the largest-magnitude entry of `command` (the first
  /// of equals); otherwise leaves it alone.
  void one_axis(SmallVec* command) const;
  /// Whether `one_axis` reduces commands.
  [[nodiscard]] bool one_axis_enabled() const { return one_axis_; }

 private:
  double start_probability_ = 0.0;
  double log_median_s_ = 0.0;
  double log_sd_ = 0.0;
  double dt_s_ = 0.0;
  bool one_axis_ = false;
};

}  // namespace telos::models
