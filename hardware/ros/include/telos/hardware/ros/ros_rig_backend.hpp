#pragma once

#include "telos/hardware/hil_rig.hpp"

namespace telos::hardware::ros {

/// The ROS 1 half of a hardware-in-the-loop rig (`hardware::HilRig`): the kinova-ros driver's
/// `RosRobotLink` and the `RosJoyInput` of a /joy topic, each waited for at most 10 s after it
/// joins the graph (a note on stdout when it did not come, unless quiet). A program that links
/// the ROS bridge registers it with `hardware::register_ros_rig(&rig_backend())`.
[[nodiscard]] const RosRigBackend& rig_backend();

}  // namespace telos::hardware::ros
