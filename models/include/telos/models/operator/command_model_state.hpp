#pragma once

#include <cstddef>
#include <cstdint>

#include "telos/core/eigen.hpp"
#include "telos/models/operator/control_mode.hpp"

namespace telos::models {

/// The mutable part of an operator's command model (docs/operator.md, Operator models): the
/// correlated direction error, the submovement in progress, the idle bout in progress and a
/// replayed log's position. A plain, fixed-size value inside `OperatorState`.
struct CommandModelState {
  /// `correlated`: the direction error as a rotation vector (rad), an OU process per component.
  Vec3 direction_error = Vec3::Zero();
  /// `submovement`: the displacement of the current submovement per twist component (m, rad).
  Twist amplitude = Twist::Zero();
  ControlMode submovement_mode = ControlMode::kFull;  ///< the mode it was planned in
  std::int64_t submovement_tick = 0;                  ///< ticks into it
  std::int64_t submovement_ticks = 0;                 ///< its length; 0: none in progress
  double submovement_gain = 1.0;                      ///< the profile's gain (held at the rim)
  std::int64_t gap_left = 0;                          ///< reaction-gap ticks before the next
  int submovements = 0;                               ///< planned since the goal last changed
  /// Hesitation: idle ticks left in the current bout.
  std::int64_t idle_left = 0;
  /// `log`: the row whose command is being held.
  std::size_t log_row = 0;
};

}  // namespace telos::models
