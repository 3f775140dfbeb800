#include "telos/models/operator/sip_n_puff_interface.hpp"

#include <cmath>
#include <string>

#include "raw_signal_check.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

void SipNPuffOptions::validate(std::string_view source) const {
  speeds.validate(source);
  const bool finite = std::isfinite(soft_threshold) && std::isfinite(dead_band_threshold) &&
                      std::isfinite(hard_threshold);
  if (!finite || soft_threshold <= 0.0 || soft_threshold >= dead_band_threshold ||
      dead_band_threshold >= hard_threshold || hard_threshold >= 1.0) {
    throw InputError(InputLocation(std::string(source)),
                     "interface.soft_threshold, interface.dead_band_threshold, "
                     "interface.hard_threshold: expected 0 < soft < dead band < hard < 1, got " +
                         detail::format_double(soft_threshold) + ", " +
                         detail::format_double(dead_band_threshold) + ", " +
                         detail::format_double(hard_threshold));
  }
}

PressureLevel SipNPuffOptions::classify(double pressure) const {
  const double p = std::abs(pressure);
  if (p < soft_threshold) return PressureLevel::kNothing;
  if (p < dead_band_threshold) return PressureLevel::kSoft;
  if (p < hard_threshold) return PressureLevel::kDeadBand;
  return PressureLevel::kHard;
}

SipNPuffInterface::SipNPuffInterface(SipNPuffOptions options) : options_(options) {
  options_.validate("sip-n-puff options");
}

InterfaceOutput SipNPuffInterface::step(const DeviceSignal& signal, std::int64_t tick,
                                        InterfaceState* state) const {
  TELOS_CHECK(state != nullptr, "SipNPuffInterface::step needs a state");
  detail::check_raw_channel(signal.pressure, device_name(), "pressure", tick);
  InterfaceOutput out;
  const PressureLevel level = options_.classify(signal.pressure);
  const std::size_t n = kModes.size();
  if (state->locked) {
    if (level == PressureLevel::kNothing) state->locked = false;
  } else if (level == PressureLevel::kHard) {
    const std::size_t step = signal.pressure > 0.0 ? 1 : n - 1;
    state->mode_index = static_cast<std::uint8_t>((state->mode_index + step) % n);
    ++state->mode_switches;
    state->locked = true;
    out.mode_switched = true;
  }
  out.mode = kModes[state->mode_index];
  if (!state->locked && level == PressureLevel::kSoft) {
    const double sign = signal.pressure > 0.0 ? 1.0 : -1.0;
    const InterfaceSpeeds& s = options_.speeds;
    switch (out.mode) {
      case ControlMode::kForwardBack:
      case ControlMode::kLeftRight:
      case ControlMode::kUpDown:
        out.twist[static_cast<int>(out.mode) - static_cast<int>(ControlMode::kForwardBack)] =
            sign * s.max_linear;
        break;
      case ControlMode::kLateralOrientation:
      case ControlMode::kVerticalOrientation:
      case ControlMode::kWristOrientation:
        out.twist[3 + static_cast<int>(out.mode) -
                  static_cast<int>(ControlMode::kLateralOrientation)] = sign * s.max_angular;
        break;
      case ControlMode::kFinger:
        out.gripper_rate = sign * s.max_gripper;
        break;
      default:
        TELOS_CHECK(false, "sip-n-puff in a mode it does not have");
    }
  }
  return out;
}

double SipNPuffInterface::soft_level() const {
  return 0.5 * (options_.soft_threshold + options_.dead_band_threshold);
}

double SipNPuffInterface::hard_level() const { return 0.5 * (options_.hard_threshold + 1.0); }

DeviceSignal SipNPuffInterface::move_signal(ControlMode mode, const SmallVec& command) const {
  TELOS_CHECK(mode_index(mode).has_value(), "sip-n-puff has no such mode");
  TELOS_CHECK(command.size() == 1, "sip-n-puff commands are one-dimensional");
  DeviceSignal out;
  if (command[0] != 0.0) out.pressure = std::copysign(soft_level(), command[0]);
  return out;
}

DeviceSignal SipNPuffInterface::switch_signal(int direction) const {
  TELOS_CHECK(direction == 1 || direction == -1, "switch direction must be +1 or -1");
  DeviceSignal out;
  out.pressure = direction * hard_level();
  return out;
}

ModeSwitchPlan SipNPuffInterface::switch_plan(ControlMode from, ControlMode to) const {
  const auto i = mode_index(from);
  const auto j = mode_index(to);
  TELOS_CHECK(i && j, "sip-n-puff switch plan between modes it does not have");
  const std::size_t n = kModes.size();
  const auto forward = static_cast<int>((*j + n - *i) % n);
  const int backward = forward == 0 ? 0 : static_cast<int>(n) - forward;
  // The shorter way round; a tie goes forward.
  if (backward < forward) return {backward, -1};
  return {forward, 1};
}

}  // namespace telos::models
