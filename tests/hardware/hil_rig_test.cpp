// The one factory of a hardware-in-the-loop run's link and input device: what --robot, --input
// and --map name is checked before anything joins a network, a recorded log is a device from
// the start, and a ROS request in a program without the ROS bridge is a located error.
#include "telos/hardware/hil_rig.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

std::string error_of(const HilRigRequest& request) {
  try {
    HilRig rig(request);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

HilRigRequest udp(std::string input = "sim", std::string map = {}) {
  HilRigRequest r;
  r.robot = "udp://127.0.0.1:40001";
  r.input = std::move(input);
  r.map = std::move(map);
  return r;
}

TEST(HilRig, NeedsRosOnlyForARosRobotOrInput) {
  EXPECT_FALSE(needs_ros(udp()));
  EXPECT_FALSE(needs_ros(udp("log:x.csv")));
  EXPECT_TRUE(needs_ros(udp("ros:/joy", "pad.joy")));
  HilRigRequest r = udp();
  r.robot = "ros:m1n6s200_driver";
  EXPECT_TRUE(needs_ros(r));
}

TEST(HilRig, ARecordedLogIsTheInputBeforeAndAfterConnecting) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "hil_rig_session.csv";
  std::ofstream(path) << "t_s,x,y,twist,mode_button,pressure\n0,0.5,0,0,0,0\n";
  HilRig rig(udp("log:" + path.string()));
  ASSERT_NE(rig.input(), nullptr);
  EXPECT_EQ(rig.input()->poll().x, 0.5);
  rig.connect();
  EXPECT_EQ(rig.link().describe(), "udp://127.0.0.1:40001");
  EXPECT_TRUE(rig.link_notes().empty());
  EXPECT_EQ(rig.timing_json(HilResult{}), HilResult{}.to_json()) << "no link report to add";
}

TEST(HilRig, TheSimulatedOperatorHasNoDevice) {
  HilRig rig(udp());
  EXPECT_EQ(rig.input(), nullptr);
}

TEST(HilRig, BadNamesAreLocatedErrors) {
  EXPECT_NE(error_of(udp("joystick")).find("--input: expected 'sim'"), std::string::npos)
      << error_of(udp("joystick"));
  EXPECT_NE(error_of(udp("sim", "pad.map")).find("--map"), std::string::npos);
  EXPECT_NE(error_of(udp("evdev:/dev/input/event7")).find("needs --map MAPFILE"),
            std::string::npos);
  EXPECT_NE(error_of(udp("log:missing.csv")).find("missing.csv"), std::string::npos);
  HilRigRequest bad_url = udp();
  bad_url.robot = "tcp://127.0.0.1:1";
  EXPECT_NE(error_of(bad_url), "accepted");
}

TEST(HilRig, ARosRequestWithoutTheRosBridgeSaysSo) {
  ASSERT_EQ(ros_rig(), nullptr) << "this test program links no ROS bridge";
  HilRigRequest r = udp();
  r.robot = "ros:m1n6s200_driver";
  const std::string message = error_of(r);
  EXPECT_NE(message.find("ros:m1n6s200_driver"), std::string::npos) << message;
  EXPECT_NE(message.find("without the ROS 1 bridge"), std::string::npos) << message;
}

}  // namespace
}  // namespace telos::hardware
