#include "telos/models/operator/control_interface.hpp"

#include <array>
#include <cmath>
#include <string>

#include "raw_signal_check.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models {

namespace {
constexpr std::array<std::string_view, 2> kKindNames = {"joystick", "sip-n-puff"};

void check_speed(double value, std::string_view key, std::string_view source) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw InputError(InputLocation(std::string(source)),
                     std::string(key) + ": expected a finite positive speed, got " +
                         detail::format_double(value));
  }
}
}  // namespace

std::string_view interface_kind_name(InterfaceKind kind) {
  return kKindNames[static_cast<std::size_t>(kind)];
}

std::optional<InterfaceKind> parse_interface_kind(std::string_view name) {
  for (std::size_t i = 0; i < kKindNames.size(); ++i) {
    if (kKindNames[i] == name) return static_cast<InterfaceKind>(i);
  }
  return std::nullopt;
}

void InterfaceSpeeds::validate(std::string_view source) const {
  check_speed(max_linear, "interface.max_linear", source);
  check_speed(max_angular, "interface.max_angular", source);
  check_speed(max_gripper, "interface.max_gripper", source);
}

ControlMode ControlInterface::active_mode(const InterfaceState& state) const {
  const auto all = modes();
  TELOS_CHECK(state.mode_index < all.size(), "interface state's mode index out of range");
  return all[state.mode_index];
}

TwistMask ControlInterface::active_subspace(const InterfaceState& state) const {
  return twist_mask(active_mode(state));
}

std::optional<std::size_t> ControlInterface::mode_index(ControlMode mode) const {
  const auto all = modes();
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i] == mode) return i;
  }
  return std::nullopt;
}

}  // namespace telos::models
