#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "telos/core/eigen.hpp"
#include "telos/models/operator/control_mode.hpp"
#include "telos/models/operator/device_signal.hpp"

namespace telos::models {

/// The control interfaces telos simulates (docs/operator.md, "Control interfaces").
enum class InterfaceKind : std::uint8_t { kJoystick, kSipNPuff };

/// "joystick" or "sip-n-puff", as written in scenario files.
[[nodiscard]] std::string_view interface_kind_name(InterfaceKind kind);
/// The kind called `name`, or nothing.
[[nodiscard]] std::optional<InterfaceKind> parse_interface_kind(std::string_view name);

/// Full-scale speeds of an interface (docs/operator.md): what a full deflection or soft puff gives.
struct InterfaceSpeeds {
  double max_linear = 0.15;  ///< m/s, `interface.max_linear`
  double max_angular = 0.5;  ///< rad/s, `interface.max_angular`
  double max_gripper = 1.0;  ///< gripper closure fraction per second, `interface.max_gripper`

  /// Throws `telos::InputError` naming `source` and the key (e.g. "interface.max_linear") unless
  /// every speed is finite and positive.
  void validate(std::string_view source) const;
};

/// The mutable part of an interface: which mode is active, button/lock memory, the switch count.
/// A plain value: copy it to snapshot the interface.
struct InterfaceState {
  std::uint8_t mode_index = 0;     ///< index into `ControlInterface::modes()`
  bool button_down = false;        ///< joystick: the button level seen at the last tick
  bool locked = false;             ///< Sip-N-Puff: a hard puff/sip was read; waiting for release
  std::int64_t mode_switches = 0;  ///< how many times the active mode changed (paper §6.1)
};

/// What an interface issues for one tick of raw signal.
struct InterfaceOutput {
  ControlMode mode = ControlMode::kFull;  ///< the active mode after this tick's signal
  Twist twist = Twist::Zero();            ///< u_h in the base frame ([v; w], m/s and rad/s)
  double gripper_rate = 0.0;              ///< closure fraction per second, > 0 closes
  bool mode_switched = false;             ///< at least one mode switch at this tick
};

/// How to get from one mode to another on an interface: `presses` switch actions, each in
/// `direction` (+1 next mode, −1 previous mode).
struct ModeSwitchPlan {
  int presses = 0;
  int direction = 1;
};

/// A control interface: raw device signal in, (active mode, twist, gripper rate) out. The
/// interface object is const (it holds only its options); all memory is in `InterfaceState`.
/// Implementations: `JoystickInterface`, `SipNPuffInterface`.
class ControlInterface {
 public:
  virtual ~ControlInterface() = default;

  [[nodiscard]] virtual InterfaceKind kind() const = 0;
  /// The device's name in error messages and traces, e.g. "joystick".
  [[nodiscard]] std::string_view device_name() const { return interface_kind_name(kind()); }
  /// The interface's modes in switching order (switching wraps around the ends).
  [[nodiscard]] virtual std::span<const ControlMode> modes() const = 0;
  [[nodiscard]] virtual const InterfaceSpeeds& speeds() const = 0;
  /// True when the twist scales with the deflection (joystick); false for on/off input
  /// (Sip-N-Puff: a soft puff moves at full speed).
  [[nodiscard]] virtual bool proportional() const = 0;

  /// The state at the start of a trial: the first mode active, nothing held, no switches.
  [[nodiscard]] InterfaceState initial_state() const { return {}; }
  /// The mode active in `state`.
  [[nodiscard]] ControlMode active_mode(const InterfaceState& state) const;
  /// The twist components the active mode commands (the subspace the action observation of
  /// docs/model.md compares on).
  [[nodiscard]] TwistMask active_subspace(const InterfaceState& state) const;

  /// Turns one tick of raw signal into the interface's output and advances `state`.
  /// @pre `state` came from this interface's `initial_state()` and earlier `step` calls.
  /// Throws `telos::InputError` naming the device and `tick` when a channel the device reads is
  /// NaN, infinite or outside [−1, 1]. Allocates nothing.
  [[nodiscard]] virtual InterfaceOutput step(const DeviceSignal& signal, std::int64_t tick,
                                             InterfaceState* state) const = 0;

  /// The raw signal that commands `command` in `mode`: `command` has one entry per component of
  /// the mode's subspace (one for finger mode: > 0 closes), each in [−1, 1] as a fraction of full
  /// speed. On/off interfaces use only the signs. What an operator's hand does, before tremor.
  /// @pre `mode` is one of `modes()` and `command.size()` matches it.
  [[nodiscard]] virtual DeviceSignal move_signal(ControlMode mode,
                                                 const SmallVec& command) const = 0;
  /// The raw signal of one switch action in `direction` (+1 next, −1 previous).
  /// @pre the interface can switch in `direction`.
  [[nodiscard]] virtual DeviceSignal switch_signal(int direction) const = 0;
  /// The fewest switch actions from `from` to `to` (the shorter way round where the interface
  /// can go both ways). @pre both are in `modes()`.
  [[nodiscard]] virtual ModeSwitchPlan switch_plan(ControlMode from, ControlMode to) const = 0;

  /// The index of `mode` in `modes()`, or nothing.
  [[nodiscard]] std::optional<std::size_t> mode_index(ControlMode mode) const;
};

}  // namespace telos::models
