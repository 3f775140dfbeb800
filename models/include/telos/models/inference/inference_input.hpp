#pragma once

#include <span>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/operator/control_mode.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// What every estimator sees at one inference step. Views only: the spans must outlive the
/// step that reads them.
struct InferenceInput {
  double time_s = 0.0;                     ///< the step's time (s); strictly increasing
  Pose end_effector;                       ///< end-effector pose in the base frame
  Twist user_twist = Twist::Zero();        ///< u_h: the user's command as a base-frame twist
  bool user_twist_valid = true;            ///< false when there is no user command this step
  ControlMode mode = ControlMode::kFull;   ///< the active control mode
  std::span<const Twist> autonomy_twists;  ///< u_r(g), one per goal (docs/model.md)
  std::span<const Goal> goals;             ///< the goal set, in goal-index order
};

}  // namespace telos::models
