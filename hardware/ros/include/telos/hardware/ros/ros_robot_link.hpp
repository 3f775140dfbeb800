#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "telos/hardware/arm_limits.hpp"
#include "telos/hardware/robot_link.hpp"

namespace telos::hardware::ros {

/// The driver prefix of "ros:PREFIX" (e.g. "ros:m1n6s200_driver" → "/m1n6s200_driver"; "ros:"
/// alone gives the default prefix). Throws `telos::InputError` naming the text and what was
/// expected (a ROS graph name: letters, digits, '_' and '/').
[[nodiscard]] std::string parse_ros_robot_url(std::string_view url);

/// Where the gripper state comes from (kinova-ros takes no finger velocity with joint commands).
enum class GripperSource : std::uint8_t {
  kCommanded,      ///< telos integrates its own gripper commands; the real fingers do not move
  kFingerPosition  ///< `<prefix>/out/finger_position`, for a gripper closed by other means
};

struct RosLinkOptions {
  std::string prefix = "/m1n6s200_driver";  ///< the driver's namespace
  double dt_s = 0.01;                       ///< telos's tick, s (one `poll` per tick)
  /// The newest joint state may be this old before the link stops predicting and reports no
  /// state (the bridge then ends the run after its `missing_state_ticks`), s. The default covers
  /// the driver's 10 Hz `feedback_publish_rate` with two messages late.
  double feedback_timeout_s = 0.3;
  /// Between joint-state messages, predict the angles with the commanded velocities (each poll
  /// then yields a state); off: only real messages are states.
  bool predict = true;
  GripperSource gripper = GripperSource::kCommanded;
  /// FingerPosition reading of a closed gripper (encoder counts).
  double finger_max_turn = 6800.0;
  ArmLimits limits;  ///< for the prediction (bounded joints stop at their limits)
};

/// What the link saw of the driver's topics.
struct RosLinkReport {
  std::uint64_t joint_states = 0;            ///< joint_state messages received
  std::uint64_t malformed_joint_states = 0;  ///< with missing joints or non-finite values
  std::uint64_t finger_positions = 0;        ///< finger_position messages received
  std::uint64_t predicted_states = 0;        ///< states the link predicted between messages
  std::uint64_t zeroed_commands = 0;         ///< commands replaced by zero once unreachable
  double max_feedback_gap_s = 0.0;           ///< longest wait between two joint states, s
  /// Header stamps (s, the driver's clock) of the first and the newest well-formed joint state:
  /// with their count, `joint_states - malformed_joint_states`, the rate the driver published
  /// at, whatever transport and scheduling delayed (0 before the first).
  double first_state_stamp_s = 0.0;
  double last_state_stamp_s = 0.0;
  bool driver_gone = false;                  ///< the joint_state publisher disconnected
  bool master_lost = false;                  ///< the master stopped answering
};

/// A `RobotLink` to the kinova-ros driver: publishes `kinova_msgs/JointVelocity` (deg/s) on
/// `<prefix>/in/joint_velocity` or `kinova_msgs/PoseVelocity` on `<prefix>/in/cartesian_velocity`
/// per command, subscribes to `<prefix>/out/joint_state` and `<prefix>/out/finger_position`.
///
/// `poll` turns the newest joint state into a `StatePacket` (sequence numbers are the link's own;
/// `tick_echo` is the newest command's tick). Between messages it predicts with the commanded
/// velocities, up to `feedback_timeout_s`. Once the driver's publisher disconnects or the master
/// is lost, `peer_unreachable()` is true, `poll` reports no state and every command published
/// is zero velocity. Never blocks, never throws once constructed.
class RosRobotLink final : public RobotLink {
 public:
  /// Joins the ROS graph (see `RosNode::acquire`, which may throw `telos::InputError`).
  explicit RosRobotLink(RosLinkOptions options);
  ~RosRobotLink() override;
  RosRobotLink(const RosRobotLink&) = delete;
  RosRobotLink& operator=(const RosRobotLink&) = delete;

  /// Waits until the driver's joint_state publisher and command subscribers are connected,
  /// at most `timeout_s`. Returns false on timeout (the run then ends with `no-driver`).
  bool wait_for_driver(double timeout_s);

  bool send(const CommandPacket& command) override;
  std::optional<StatePacket> poll() override;
  [[nodiscard]] const LinkCounters& counters() const override;
  [[nodiscard]] bool peer_unreachable() const override;
  /// e.g. "ros:/m1n6s200_driver (master http://127.0.0.1:11311)".
  [[nodiscard]] std::string describe() const override;
  [[nodiscard]] RosLinkReport report() const;
  /// The report as a JSON object.
  [[nodiscard]] std::string report_json() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace telos::hardware::ros
