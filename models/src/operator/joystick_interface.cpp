#include "telos/models/operator/joystick_interface.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "raw_signal_check.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {
constexpr std::array<std::string_view, 3> kAxisNames = {"axis x", "axis y", "axis twist"};
}  // namespace

void JoystickOptions::validate(std::string_view source) const {
  speeds.validate(source);
  if (!std::isfinite(dead_zone) || dead_zone < 0.0 || dead_zone >= 1.0) {
    throw InputError(
        InputLocation(std::string(source)),
        "interface.dead_zone: expected a value in [0, 1), got " + detail::format_double(dead_zone));
  }
}

JoystickInterface::JoystickInterface(JoystickOptions options) : options_(options) {
  options_.validate("joystick options");
}

InterfaceOutput JoystickInterface::step(const DeviceSignal& signal, std::int64_t tick,
                                        InterfaceState* state) const {
  TELOS_CHECK(state != nullptr, "JoystickInterface::step needs a state");
  for (std::size_t i = 0; i < 3; ++i) {
    detail::check_raw_channel(signal.axes[i], device_name(), kAxisNames[i], tick);
  }
  InterfaceOutput out;
  // Every press the device counted since the last tick switches, however short; without a
  // count, a press is the button's rising edge (holding it does nothing more).
  const bool rising = signal.button && !state->button_down;
  const int presses = std::max(signal.presses, rising ? 1 : 0);
  if (presses > 0) {
    const auto n = static_cast<std::size_t>(presses) % kModes.size();
    state->mode_index = static_cast<std::uint8_t>((state->mode_index + n) % kModes.size());
    state->mode_switches += presses;
    out.mode_switched = true;
  }
  state->button_down = signal.button;
  out.mode = kModes[state->mode_index];

  const double dz = options_.dead_zone;
  std::array<double, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) {
    const double a = signal.axes[i];
    const double mag = std::abs(a);
    c[i] = mag < dz ? 0.0 : std::copysign((mag - dz) / (1.0 - dz), a);
  }
  const InterfaceSpeeds& s = options_.speeds;
  switch (out.mode) {
    case ControlMode::kTranslation:
      for (int i = 0; i < 3; ++i) out.twist[i] = s.max_linear * c[static_cast<std::size_t>(i)];
      break;
    case ControlMode::kWrist:
      for (int i = 0; i < 3; ++i) {
        out.twist[3 + i] = s.max_angular * c[static_cast<std::size_t>(i)];
      }
      break;
    case ControlMode::kFinger:
      out.gripper_rate = s.max_gripper * c[0];
      break;
    default:
      TELOS_CHECK(false, "joystick in a mode it does not have");
  }
  return out;
}

DeviceSignal JoystickInterface::move_signal(ControlMode mode, const SmallVec& command) const {
  const int dim = mode == ControlMode::kFinger ? 1 : subspace_dimension(mode);
  TELOS_CHECK(mode_index(mode).has_value(), "joystick has no such mode");
  TELOS_CHECK(command.size() == dim, "joystick command size does not match the mode");
  DeviceSignal out;
  const double dz = options_.dead_zone;
  for (int i = 0; i < dim; ++i) {
    const double c = command[i];
    // The inverse of the dead-zone map, so that the interface reads back `c` exactly.
    out.axes[static_cast<std::size_t>(i)] =
        c == 0.0 ? 0.0 : std::copysign(dz + (1.0 - dz) * std::min(1.0, std::abs(c)), c);
  }
  return out;
}

DeviceSignal JoystickInterface::switch_signal(int direction) const {
  TELOS_CHECK(direction == 1, "the joystick button only cycles forward");
  DeviceSignal out;
  out.button = true;
  return out;
}

ModeSwitchPlan JoystickInterface::switch_plan(ControlMode from, ControlMode to) const {
  const auto i = mode_index(from);
  const auto j = mode_index(to);
  TELOS_CHECK(i && j, "joystick switch plan between modes it does not have");
  const std::size_t n = kModes.size();
  return {static_cast<int>((*j + n - *i) % n), 1};
}

}  // namespace telos::models
