#pragma once
/// @file Conversions between telos's units and the kinova-ros driver's, without ROS types, so
/// that they can be tested (and read) on their own. docs/ros.md has the conventions.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "telos/hardware/arm_limits.hpp"

namespace telos::hardware::ros {

/// `kinova_msgs/JointVelocity` fields joint1..joint7, deg/s (joint7 is 0 on a 6-joint MICO).
using KinovaJointVelocity = std::array<float, 7>;
/// `kinova_msgs/PoseVelocity` fields: linear x y z (m/s), then angular x y z (rad/s).
using KinovaPoseVelocity = std::array<float, 6>;

/// Joint velocities (rad/s) as the driver's JointVelocity (deg/s). @pre finite values.
[[nodiscard]] KinovaJointVelocity to_kinova_joint_velocity(const std::array<double, 6>& qdot);
/// A twist `[v; w]` (m/s, rad/s, base frame) as the driver's PoseVelocity (same units).
[[nodiscard]] KinovaPoseVelocity to_kinova_pose_velocity(const std::array<double, 6>& twist);

/// The robot name of a driver prefix: "m1n6s200_driver" → "m1n6s200" (the prefix itself when
/// it does not end in "_driver"; a leading '/' is dropped).
[[nodiscard]] std::string robot_name(std::string_view prefix);

/// Where the six arm joints sit in a JointState message.
struct JointOrder {
  std::array<int, 6> index{};  ///< message position of joints 1..6
};

/// Finds joints 1..6 in a JointState's `names`: a name ending in "joint_<i>" (kinova-ros writes
/// "<robot>_joint_<i>"); with no names at all, positions 0..5. Returns nothing, with `why`
/// filled in, when a joint is missing or named twice.
[[nodiscard]] std::optional<JointOrder> find_arm_joints(std::span<const std::string_view> names,
                                                        std::string* why);

/// Joint angles (docs/robot.md) from the driver's positions (rad, Kinova actuator angles converted
/// by the driver): the continuous joints 1, 4, 5, 6 wrapped into [0, 2π) like telos's own
/// integration; the bounded joints 2, 3 as they are. Nothing if any value is not finite.
[[nodiscard]] std::optional<std::array<double, 6>> joint_angles_from_driver(
    std::span<const double> positions, const JointOrder& order);

/// Gripper closure 0 (open) .. 1 (closed) from `kinova_msgs/FingerPosition` fingers 1 and 2
/// (encoder counts, 0 open): their mean over `finger_max_turn`, clamped. Nothing if not finite.
[[nodiscard]] std::optional<double> gripper_from_fingers(double finger1, double finger2,
                                                         double finger_max_turn);

/// The joint angles after holding `qdot` (rad/s) for `dt_s` from `q`: the prediction between
/// two joint-state messages. Bounded joints stop at `limits`, continuous ones wrap into [0, 2π).
[[nodiscard]] std::array<double, 6> predict_joints(const std::array<double, 6>& q,
                                                   const std::array<double, 6>& qdot, double dt_s,
                                                   const ArmLimits& limits);

}  // namespace telos::hardware::ros
