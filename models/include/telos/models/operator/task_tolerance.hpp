#pragma once

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"

namespace telos::models {

/// How close the end effector must be to a goal pose for the task to be done (docs/model.md).
struct TaskTolerance {
  double position_m = 0.02;
  double rotation_rad = 0.1;
};

/// True when `ee` is within `tolerance` of `goal` in position and in rotation angle.
[[nodiscard]] bool within_tolerance(const Pose& ee, const Pose& goal,
                                    const TaskTolerance& tolerance = {});

/// Task completion (docs/model.md): the gripper is closed (`gripper_closure >= 1`, fraction) while
/// the end effector is within `tolerance` of the intended goal's pose.
[[nodiscard]] bool task_complete(const Pose& ee, const Pose& intended_goal, double gripper_closure,
                                 const TaskTolerance& tolerance = {});

}  // namespace telos::models
