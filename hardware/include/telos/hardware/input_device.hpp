#pragma once

#include <string>

#include "telos/hardware/input_sample.hpp"

namespace telos::hardware {

/// An operator's input device, polled once per tick: a Linux evdev device (`EvdevInput`), a
/// ROS `/joy` topic (`ros::RosJoyInput`) or a recorded device log (`RecordedInput`). Every
/// implementation follows the same contract, checked by one conformance suite
/// (tests/hardware/input_device_conformance_test.cpp):
///
/// * `poll` never blocks and never throws; it returns the device's current sample, with the
///   mode-button presses since the previous `poll` (a press shorter than a tick still counts);
/// * every axis in [−1, 1], the pressure in [−1, 1];
/// * once the device fails, `fault()` says why, `fault_message()` is one line naming the
///   device, and every later sample is neutral with `connected == false`; a fault is final.
class InputDevice {
 public:
  virtual ~InputDevice() = default;
  /// Reads what arrived and returns the current sample (neutral after a fault). The reference
  /// is valid until the next call.
  virtual const InputSample& poll() = 0;
  /// Why the device stopped delivering, `kNone` while it works.
  [[nodiscard]] virtual InputFault fault() const = 0;
  /// e.g. "/dev/input/event3: device-gone (No such device)"; empty without a fault.
  [[nodiscard]] virtual std::string fault_message() const = 0;
};

}  // namespace telos::hardware
