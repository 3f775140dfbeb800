#pragma once

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"

namespace telos::models {

/// How close the end effector must be to a goal pose for the task to count as done
/// (docs/model.md, "Metrics").
struct TaskTolerance {
  double position_m = 0.02;
  double rotation_rad = 0.1;
};

/// True when `ee` is within `tolerance` of `goal` in position and in rotation angle.
[[nodiscard]] bool within_tolerance(const Pose& ee, const Pose& goal,
                                    const TaskTolerance& tolerance = {});

/// The gripper closure (fraction, 0 open … 1 closed) from which the gripper counts as closed
/// around an object. Closing ramps the closure at the finger speed, and a gripper that holds an
/// object stops short of fully closed, so "closed" is 95 %, not 100 %.
inline constexpr double kClosedGripper = 0.95;

/// Task completion (docs/model.md, "Metrics"), the one definition of "done" (a simulated trial, hardware in the
/// loop and the operator tests all ask this): the gripper is closed (`gripper_closure >=
/// kClosedGripper`) while the end effector is within `tolerance` of the intended goal's pose.
[[nodiscard]] bool task_complete(const Pose& ee, const Pose& intended_goal, double gripper_closure,
                                 const TaskTolerance& tolerance = {});

}  // namespace telos::models
