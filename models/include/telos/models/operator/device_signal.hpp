#pragma once

#include <array>

namespace telos::models {

/// One tick of raw input from a control device, before any interface logic. A simulated operator,
/// a recorded log and a real device all produce this; the `ControlInterface` turns it into a mode
/// and a twist. Channels a device does not have stay zero.
struct DeviceSignal {
  /// Joystick axes `(x, y, twist)`, each in [−1, 1] (dimensionless deflection).
  std::array<double, 3> axes{};
  /// Joystick mode button, true while it is held down (or pressed since the previous tick).
  bool button = false;
  /// Joystick mode-button presses since the previous tick, from a device that counts them
  /// (a recorded log, evdev, `/joy`): every one is a mode switch, however short, so two presses
  /// between two ticks switch twice. 0 from a source that only holds the button (a simulated
  /// operator): the interface then counts the button's rising edge.
  int presses = 0;
  /// Sip-N-Puff pressure in [−1, 1], puff > 0, sip < 0 (dimensionless, full scale).
  double pressure = 0.0;

  friend bool operator==(const DeviceSignal&, const DeviceSignal&) = default;
};

}  // namespace telos::models
