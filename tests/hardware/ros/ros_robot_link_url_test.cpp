#include <gtest/gtest.h>

#include <string>

#include "telos/core/input_error.hpp"
#include "telos/hardware/ros/ros_robot_link.hpp"

namespace telos::hardware::ros {
namespace {

std::string message(const std::string& url) {
  try {
    (void)parse_ros_robot_url(url);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RosRobotUrl, ParsesPrefixes) {
  EXPECT_EQ(parse_ros_robot_url("ros:m1n6s200_driver"), "/m1n6s200_driver");
  EXPECT_EQ(parse_ros_robot_url("ros:/lab/m1n6s300_driver"), "/lab/m1n6s300_driver");
  EXPECT_EQ(parse_ros_robot_url("ros:"), "/m1n6s200_driver");  // the default
}

TEST(RosRobotUrl, RejectsWithTheReason) {
  EXPECT_NE(message("udp://127.0.0.1:1").find("expected ros:PREFIX"), std::string::npos);
  EXPECT_NE(message("ros:9arm").find("not starting with a digit"), std::string::npos);
  EXPECT_NE(message("ros:arm driver").find("got 'arm driver'"), std::string::npos);
  EXPECT_NE(message("ros:arm//x").find("expected a ROS graph name"), std::string::npos);
  EXPECT_NE(message("ros:arm/").find("expected a ROS graph name"), std::string::npos);
}

}  // namespace
}  // namespace telos::hardware::ros
