#pragma once

#include <array>
#include <span>
#include <string_view>

#include "telos/models/operator/control_interface.hpp"

namespace telos::models {

/// Options of the 3-axis joystick (docs/operator.md, "3-axis joystick").
struct JoystickOptions {
  InterfaceSpeeds speeds;
  double dead_zone = 0.05;  ///< |axis| below this reads as 0, `interface.dead_zone`

  /// Throws `telos::InputError` naming `source` and the key unless the speeds are valid and the
  /// dead zone is in [0, 1).
  void validate(std::string_view source) const;
};

/// The Kinova 3-axis joystick: axes `(x, y, twist)` in [−1, 1], a button that cycles the modes
/// translation → wrist → finger → translation on each press: each of the presses a device
/// counted since the previous tick (`DeviceSignal::presses`, so two presses between two ticks
/// switch twice), or, from a signal without a count, the button's rising edge.
///
/// After the dead zone an axis reads `sign(a) (|a| − dz) / (1 − dz)`, continuous at the dead zone
/// and ±1 at full deflection. Translation mode: x → vx (forward), y → vy (left), twist → vz (up),
/// times `max_linear`; wrist mode: the same axes → wx, wy, wz times `max_angular`; finger mode:
/// x → gripper rate times `max_gripper` (> 0 closes). The mode a press selects applies already to
/// the axes of the same tick.
class JoystickInterface final : public ControlInterface {
 public:
  /// Throws `telos::InputError` when `options` are invalid (see `JoystickOptions::validate`).
  explicit JoystickInterface(JoystickOptions options = {});

  [[nodiscard]] InterfaceKind kind() const override { return InterfaceKind::kJoystick; }
  [[nodiscard]] std::span<const ControlMode> modes() const override { return kModes; }
  [[nodiscard]] const InterfaceSpeeds& speeds() const override { return options_.speeds; }
  [[nodiscard]] bool proportional() const override { return true; }
  [[nodiscard]] const JoystickOptions& options() const { return options_; }

  [[nodiscard]] InterfaceOutput step(const DeviceSignal& signal, std::int64_t tick,
                                     InterfaceState* state) const override;
  [[nodiscard]] DeviceSignal move_signal(ControlMode mode, const SmallVec& command) const override;
  /// A button press; @pre `direction == +1` (the button only cycles forward).
  [[nodiscard]] DeviceSignal switch_signal(int direction) const override;
  [[nodiscard]] ModeSwitchPlan switch_plan(ControlMode from, ControlMode to) const override;

 private:
  static constexpr std::array<ControlMode, 3> kModes = {ControlMode::kTranslation,
                                                        ControlMode::kWrist, ControlMode::kFinger};
  JoystickOptions options_;
};

}  // namespace telos::models
