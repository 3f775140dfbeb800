#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "telos/core/eigen.hpp"

namespace telos::models {

/// The control modes of telos's interfaces (docs/operator.md), and `kFull` for a 6-D device or log
/// without a mode column. Each mode commands a subset of the twist `[vx vy vz wx wy wz]` in the
/// base frame (x forward, y left, z up):
///
/// | mode | interface | twist components |
/// |---|---|---|
/// | full | any 6-D input, logs without modes | all six |
/// | translation | joystick | vx vy vz |
/// | wrist | joystick | wx wy wz |
/// | finger | both | none (gripper only) |
/// | forward-back, left-right, up-down | Sip-N-Puff | vx; vy; vz |
/// | lateral-orientation, vertical-orientation, wrist-orientation | Sip-N-Puff | wx; wy; wz |
enum class ControlMode : std::uint8_t {
  kFull,
  kTranslation,
  kWrist,
  kFinger,
  kForwardBack,
  kLeftRight,
  kUpDown,
  kLateralOrientation,
  kVerticalOrientation,
  kWristOrientation,
};
inline constexpr int kControlModeCount = 10;

/// Which twist components a mode commands.
using TwistMask = std::array<bool, 6>;

/// The components of the twist that `mode` commands.
[[nodiscard]] TwistMask twist_mask(ControlMode mode);
/// The number of twist components `mode` commands (0 for finger, 1–6 otherwise).
[[nodiscard]] int subspace_dimension(ControlMode mode);
/// `twist` with the components outside `mode`'s subspace set to zero.
[[nodiscard]] Twist project_to_mode(const Twist& twist, ControlMode mode);
/// The mode's name as written in scenario files, logs and traces, e.g. "forward-back".
[[nodiscard]] std::string_view control_mode_name(ControlMode mode);
/// The mode called `name`, or nothing.
[[nodiscard]] std::optional<ControlMode> parse_control_mode(std::string_view name);

}  // namespace telos::models
