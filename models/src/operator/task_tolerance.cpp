#include "telos/models/operator/task_tolerance.hpp"

#include "telos/models/assist/potential_field.hpp"

namespace telos::models {

bool within_tolerance(const Pose& ee, const Pose& goal, const TaskTolerance& tolerance) {
  return (ee.position - goal.position).norm() <= tolerance.position_m &&
         rotation_error(ee.orientation, goal.orientation).norm() <= tolerance.rotation_rad;
}

bool task_complete(const Pose& ee, const Pose& intended_goal, double gripper_closure,
                   const TaskTolerance& tolerance) {
  return gripper_closure >= kClosedGripper && within_tolerance(ee, intended_goal, tolerance);
}

}  // namespace telos::models
