#pragma once

#include <array>
#include <cstdint>
#include <numbers>

#include "telos/hardware/protocol.hpp"
#include "telos/models/robot/joint_limits.hpp"

namespace telos::hardware {

inline constexpr double kDegree = std::numbers::pi / 180.0;

/// The MICO's limits as both sides of the link enforce them: the model's joint, speed and gripper
/// limits (`models::JointLimits`: 36°/s on j1–j3, 48°/s on j4–j6, j2 ∈ [50°, 310°],
/// j3 ∈ [35°, 325°], the others continuous, gripper 1 travel/s) plus the end effector's.
struct ArmLimits : models::JointLimits {
  /// End-effector linear speed limit, m/s.
  double linear_speed = 0.2;
  /// End-effector angular speed limit, rad/s. The arm's data sheet gives none; telos uses the
  /// largest angular speed it ever commands (the potential field's w_max, the interfaces'
  /// max_angular).
  double angular_speed = 0.5;
};

/// A command made safe to send: finite and within the limits.
struct SafeCommand {
  std::array<double, 6> velocity{};
  double gripper_rate = 0.0;
  std::uint16_t flags = 0;  ///< `command_flags::kClamped` and/or `kNonFinite`
};

/// Makes `velocity` and `gripper_rate` safe for `mode`: any NaN/Inf makes the whole command zero
/// (flag `kNonFinite`); a command beyond the limits is scaled down uniformly, so that its
/// direction is kept, until it meets them (flag `kClamped`). In Cartesian mode the linear and
/// angular parts are scaled separately (as in docs/model.md). The gripper rate is clamped alone.
[[nodiscard]] SafeCommand make_safe(CommandMode mode, const std::array<double, 6>& velocity,
                                    double gripper_rate, const ArmLimits& limits);

}  // namespace telos::hardware
