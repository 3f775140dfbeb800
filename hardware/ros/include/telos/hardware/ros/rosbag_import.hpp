#pragma once
/// @file A recorded kinova-ros session (a rosbag) as a `telos infer` log. docs/your-data.md has
/// the format, the topics and how each column is made.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "telos/models/world/goal.hpp"

namespace telos::hardware::ros {

/// What `telos import rosbag` reads and how.
struct RosbagImportRequest {
  std::filesystem::path bag;
  std::vector<models::Goal> goals;  ///< the goals the log's `goal` column names
  /// The `sensor_msgs/JointState` topic (radians, kinova-ros `<prefix>_driver/out/joint_state`);
  /// empty: the one JointState topic of the bag whose name ends in "out/joint_state".
  std::string joints_topic;
  /// The `sensor_msgs/Joy` topic; empty: no joystick, u_h is the end effector's own velocity.
  std::string joy_topic;
  std::filesystem::path joy_map;    ///< the `/joy` mapping file (docs/ros.md); needed with a topic
  std::optional<std::string> goal;  ///< the true goal of every row, by name
  std::string goal_topic;           ///< or: a `std_msgs/String` topic naming the true goal
  double rate_hz = 10.0;            ///< rows per second (one inference step each)
};

/// The log made from a bag.
struct RosbagImport {
  std::string csv;       ///< `t,x,y,z,qw,qx,qy,qz,vx,vy,vz,wx,wy,wz,mode[,goal]`
  std::size_t rows = 0;  ///< data rows of `csv`
  std::size_t joint_messages = 0;
  std::size_t joy_messages = 0;
  std::size_t goal_messages = 0;
};

/// Reads the bag and writes the log: a row every 1/`rate_hz` s from the first joint state (and
/// the first goal message, with a goal topic) to the last joint state, times from the bag's
/// record times relative to that start. Position and orientation are the MICO's forward
/// kinematics (docs/robot.md) of the newest joint state not after the row; with `/joy`, a message
/// goes through the mapping and telos's interface model (joystick or Sip-N-Puff, default
/// speeds) and the row takes the mode and u_h after the newest one; without, u_h is the end
/// effector's velocity by forward differences to the next row (the last row: from the previous
/// one) and the mode is `full`. Throws `telos::InputError` naming the bag (and topic) when it
/// cannot be read, a topic is missing or of another type, a message is malformed, or a goal
/// name is unknown.
[[nodiscard]] RosbagImport import_rosbag(const RosbagImportRequest& request);

}  // namespace telos::hardware::ros
