#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "telos/hardware/input_device.hpp"
#include "telos/hardware/ros/joy_mapping.hpp"

namespace telos::hardware::ros {

/// Raw signals (docs/operator.md) from a `sensor_msgs/Joy` topic (joy_node, or a recording). The
/// newest message is the device's state; button presses (release → press) are counted between
/// polls so a press shorter than a tick is not missed. When its publisher disconnects, or a
/// message has too few axes or buttons for the mapping, it reads as neutral from then on and
/// `fault()` says why. Never throws after construction.
class RosJoyInput final : public InputDevice {
 public:
  /// Subscribes to `topic` (joins the ROS graph: see `RosNode::acquire`, which may throw
  /// `telos::InputError`).
  RosJoyInput(const std::string& topic, JoyMapping mapping);
  ~RosJoyInput() override;
  RosJoyInput(const RosJoyInput&) = delete;
  RosJoyInput& operator=(const RosJoyInput&) = delete;

  /// Waits until a publisher is connected, at most `timeout_s`; false on timeout.
  bool wait_for_publisher(double timeout_s);
  /// The current sample (neutral before the first message and after a fault).
  const InputSample& poll() override;
  [[nodiscard]] InputFault fault() const override;
  /// e.g. "/joy: device-gone (publisher disconnected)"; empty without a fault.
  [[nodiscard]] std::string fault_message() const override;
  [[nodiscard]] std::uint64_t messages() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace telos::hardware::ros
