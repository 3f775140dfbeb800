#pragma once
/// @file The robot link and the operator's input device of one hardware-in-the-loop run, made from
/// what the command line names: the one place that chooses between the telos UDP protocol and
/// the kinova-ros driver, and between evdev, ROS /joy, a recorded device log and the simulated
/// operator. The ROS 1 half is a `RosRigBackend` that only a program linking the ROS bridge
/// registers (`telos-ros`); `telos` links no ROS library and hands a ROS request over to that
/// program (docs/hardware.md).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/input_device.hpp"
#include "telos/hardware/robot_link.hpp"

namespace telos::hardware {

/// What a run connects to, as named on the command line.
struct HilRigRequest {
  std::string robot;          ///< "udp://HOST:PORT" or "ros:PREFIX" (`--robot`)
  std::string input = "sim";  ///< "sim", "evdev:DEVICE", "ros:TOPIC" or "log:FILE" (`--input`)
  std::string map;            ///< the mapping file of an evdev or /joy input (`--map`)
  bool joystick = true;       ///< the scenario's interface is the joystick (else the Sip-N-Puff)
  std::string interface_name = "joystick";  ///< that interface's name, for messages
  double dt_s = 0.01;                       ///< the kernel tick (a recorded log's poll period), s
  bool quiet = false;  ///< print nothing while waiting for ROS peers
};

/// Whether `request` needs the ROS 1 bridge: a `ros:` robot or a `ros:` input.
[[nodiscard]] bool needs_ros(const HilRigRequest& request);

/// The ROS 1 half of a rig: the kinova-ros driver's link and the /joy input (hardware/ros).
class RosRigBackend {
 public:
  virtual ~RosRigBackend() = default;
  /// The driver's namespace in `url` ("ros:PREFIX"). Throws `telos::InputError` naming it.
  [[nodiscard]] virtual std::string robot_prefix(const std::string& url) const = 0;
  /// Loads the /joy mapping at `path`; true when it is for a joystick. Throws
  /// `telos::InputError` naming `path:line`.
  [[nodiscard]] virtual bool joy_mapping_is_joystick(const std::string& path) const = 0;
  /// Joins the ROS graph as the driver's link (waiting a bounded time for the driver).
  [[nodiscard]] virtual std::unique_ptr<RobotLink> connect_robot(const std::string& prefix,
                                                                 double dt_s,
                                                                 bool quiet) const = 0;
  /// Subscribes to `topic` with the mapping at `map` (waiting a bounded time for a publisher).
  [[nodiscard]] virtual std::unique_ptr<InputDevice> connect_joy(const std::string& topic,
                                                                 const std::string& map,
                                                                 bool quiet) const = 0;
  /// The link's own report as a JSON object, when `link` is one of this backend's; else "".
  [[nodiscard]] virtual std::string report_json(const RobotLink& link) const = 0;
  /// One-line notes on what the link saw ("ros: the driver disconnected"), if it is ours.
  [[nodiscard]] virtual std::vector<std::string> notes(const RobotLink& link) const = 0;
};

/// Makes `backend` (which outlives every rig) the ROS half of every rig made from now on.
void register_ros_rig(const RosRigBackend* backend);
/// The registered ROS half, or null in a program without the ROS bridge.
[[nodiscard]] const RosRigBackend* ros_rig();

/// The link and the device of one run, made in two steps so that nothing joins a network before
/// every input was checked: the constructor checks the URL, the input and the mapping file and
/// opens an evdev device or a recorded log; `connect` makes the link (and a /joy input).
class HilRig {
 public:
  /// Throws `telos::InputError` naming the option (`--robot`, `--input`, `--map`) or the file:
  /// a malformed URL or input, a mapping for the other interface, a device that cannot be
  /// opened, a bad log, or a ROS request in a program without the ROS bridge.
  explicit HilRig(HilRigRequest request);
  ~HilRig();
  HilRig(const HilRig&) = delete;
  HilRig& operator=(const HilRig&) = delete;

  /// Makes the link (and the /joy input). Idempotent.
  void connect();
  /// The link. @pre `connect()` was called.
  [[nodiscard]] RobotLink& link();
  [[nodiscard]] const RobotLink& link() const;
  /// The operator's device, or null for the scenario's own (simulated or replayed) operator.
  /// Valid from construction, so a trial can be built around it before anything joins a
  /// network: a /joy input reads neutral until `connect` subscribed it.
  [[nodiscard]] InputDevice* input() { return input_kind_ == InputKind::kSim ? nullptr : &input_; }
  /// `run`'s timing report (`HilResult::to_json`) with the link's own report, when it has one
  /// (the ROS link's view of the driver's topics), as the member `ros`: timing.json.
  [[nodiscard]] std::string timing_json(const HilResult& run) const;
  /// One-line notes on what the link saw ("ros: the driver disconnected"), if anything.
  [[nodiscard]] std::vector<std::string> link_notes() const;

 private:
  enum class InputKind : std::uint8_t { kSim, kEvdev, kRos, kLog };
  // The rig's input as one device from construction on: the opened device once there is one.
  class Input final : public InputDevice {
   public:
    const InputSample& poll() override { return device ? device->poll() : neutral_; }
    [[nodiscard]] InputFault fault() const override {
      return device ? device->fault() : InputFault::kNone;
    }
    [[nodiscard]] std::string fault_message() const override {
      return device ? device->fault_message() : std::string();
    }
    std::unique_ptr<InputDevice> device;

   private:
    InputSample neutral_;
  };
  void choose_input();
  void check_kind(bool joystick) const;

  HilRigRequest request_;
  InputKind input_kind_ = InputKind::kSim;
  std::string input_where_;  // the evdev device, the ROS topic or the log file
  std::string ros_prefix_;   // the ROS driver's namespace, for a ros: robot
  Input input_;
  std::unique_ptr<RobotLink> link_;
};

}  // namespace telos::hardware
