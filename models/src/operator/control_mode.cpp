#include "telos/models/operator/control_mode.hpp"

namespace telos::models {

namespace {
constexpr std::array<std::string_view, kControlModeCount> kNames = {"full",
                                                                    "translation",
                                                                    "wrist",
                                                                    "finger",
                                                                    "forward-back",
                                                                    "left-right",
                                                                    "up-down",
                                                                    "lateral-orientation",
                                                                    "vertical-orientation",
                                                                    "wrist-orientation"};
}  // namespace

TwistMask twist_mask(ControlMode mode) {
  TwistMask m{};
  switch (mode) {
    case ControlMode::kFull:
      m = {true, true, true, true, true, true};
      break;
    case ControlMode::kTranslation:
      m[0] = m[1] = m[2] = true;
      break;
    case ControlMode::kWrist:
      m[3] = m[4] = m[5] = true;
      break;
    case ControlMode::kFinger:
      break;
    case ControlMode::kForwardBack:
      m[0] = true;
      break;
    case ControlMode::kLeftRight:
      m[1] = true;
      break;
    case ControlMode::kUpDown:
      m[2] = true;
      break;
    case ControlMode::kLateralOrientation:
      m[3] = true;
      break;
    case ControlMode::kVerticalOrientation:
      m[4] = true;
      break;
    case ControlMode::kWristOrientation:
      m[5] = true;
      break;
  }
  return m;
}

int subspace_dimension(ControlMode mode) {
  int n = 0;
  for (const bool b : twist_mask(mode)) n += b ? 1 : 0;
  return n;
}

Twist project_to_mode(const Twist& twist, ControlMode mode) {
  const TwistMask m = twist_mask(mode);
  Twist out;
  for (int i = 0; i < 6; ++i) out[i] = m[static_cast<std::size_t>(i)] ? twist[i] : 0.0;
  return out;
}

std::string_view control_mode_name(ControlMode mode) {
  return kNames[static_cast<std::size_t>(mode)];
}

std::optional<ControlMode> parse_control_mode(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<ControlMode>(i);
  }
  return std::nullopt;
}

}  // namespace telos::models
