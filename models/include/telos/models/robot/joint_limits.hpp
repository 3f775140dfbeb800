#pragma once

#include <array>
#include <numbers>

#include "telos/core/eigen.hpp"

namespace telos::models {

/// Which MICO joints turn without end stops: j1, j4, j5, j6 (index 0, 3, 4, 5).
inline constexpr std::array<bool, 6> kContinuousJoint = {true, false, false, true, true, true};

/// Degrees to radians.
[[nodiscard]] constexpr double deg_to_rad(double degrees) {
  return degrees * std::numbers::pi / 180.0;
}

/// The MICO's joint and gripper limits (docs/robot.md, "Joints, limits, gripper"): Kinova's.
struct JointLimits {
  /// Joint speed limits (rad/s): 36°/s on j1–j3, 48°/s on j4–j6.
  Joints max_speed = (Joints() << deg_to_rad(36), deg_to_rad(36), deg_to_rad(36), deg_to_rad(48),
                      deg_to_rad(48), deg_to_rad(48))
                         .finished();
  /// Position limits of the bounded joints (rad); the continuous joints have none.
  double j2_min = deg_to_rad(50);
  double j2_max = deg_to_rad(310);
  double j3_min = deg_to_rad(35);
  double j3_max = deg_to_rad(325);
  /// Finger speed as a closure rate (closure units per s; closure runs from 0 open to 1 closed).
  double gripper_max_rate = 1.0;

  /// The lower position limit of joint `i` (rad), -inf for a continuous joint. @pre 0 <= i < 6.
  [[nodiscard]] double lower(int i) const;
  /// The upper position limit of joint `i` (rad), +inf for a continuous joint. @pre 0 <= i < 6.
  [[nodiscard]] double upper(int i) const;
  /// True when every bounded joint of `q` lies within its limits and `q` is finite.
  [[nodiscard]] bool within(const Joints& q) const;
};

/// Wraps an angle into [0, 2π).
[[nodiscard]] double wrap_angle(double angle);
/// Wraps an angle difference into [-π, π).
[[nodiscard]] double wrap_difference(double angle);
/// `q` with the continuous joints wrapped into [0, 2π) (the bounded ones unchanged), the
/// representation every telos component keeps and exchanges.
[[nodiscard]] Joints wrap_joints(const Joints& q);
/// `to - from`, the short way round for the continuous joints (each in [-π, π)).
[[nodiscard]] Joints joint_difference(const Joints& to, const Joints& from);
/// `from + fraction * joint_difference(to, from)`, wrapped: the straight joint-space path.
[[nodiscard]] Joints interpolate_joints(const Joints& from, const Joints& to, double fraction);

}  // namespace telos::models
