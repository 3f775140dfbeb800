// Part of telos-ros only: makes the ROS 1 bridge the ROS half of every hardware-in-the-loop rig
// (hardware/hil_rig.hpp), so that `hil --robot ros:…` and `--input ros:…` run here.
#include "telos/hardware/hil_rig.hpp"
#include "telos/hardware/ros/ros_rig_backend.hpp"

namespace {

const bool ros_rig_registered = [] {
  telos::hardware::register_ros_rig(&telos::hardware::ros::rig_backend());
  return true;
}();

}  // namespace
