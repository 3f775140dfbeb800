#include "telos/models/operator/pose_error.hpp"

#include <cmath>

namespace telos::models {

Vec3 rotation_error(const Quat& target, const Quat& current) {
  Quat q = target * current.conjugate();
  // q and −q are the same rotation; the one with w >= 0 has angle <= π.
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;  // small-angle limit of angle · axis
  const double angle = 2.0 * std::atan2(s, q.w());
  return (angle / s) * v;
}

bool within_tolerance(const Pose& ee, const Pose& goal, const TaskTolerance& tolerance) {
  return (ee.position - goal.position).norm() <= tolerance.position_m &&
         rotation_error(goal.orientation, ee.orientation).norm() <= tolerance.rotation_rad;
}

bool task_complete(const Pose& ee, const Pose& intended_goal, double gripper_closure,
                   const TaskTolerance& tolerance) {
  return gripper_closure >= 1.0 && within_tolerance(ee, intended_goal, tolerance);
}

}  // namespace telos::models
