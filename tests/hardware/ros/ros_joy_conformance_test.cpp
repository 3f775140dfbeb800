// The InputDevice conformance suite (tests/hardware/input_device_conformance.hpp) on the ROS /joy
// input: RosJoyInput subscribes to a topic of its own on the environment's master (127.0.0.1;
// tools/test.sh and .ci/run start one), a publisher of the same node delivers each sample of
// the script as a sensor_msgs/Joy message the way joy_node would (axes already in [−1, 1]),
// and shutting the publisher down is the device going away. Without a reachable master the
// tests fail, saying so.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "hardware/input_device_conformance.hpp"
#include "telos/hardware/ros/message_allocator.hpp"
#include "telos/hardware/ros/ros_joy_input.hpp"
#include "telos/hardware/ros/ros_node.hpp"

namespace telos::hardware {
namespace {

/// Holds the process's ROS node for the whole program: ROS 1 initialises once per process.
class RosEnvironment final : public ::testing::Environment {
 public:
  void SetUp() override {
    if (ros::ros_master_reachable()) node_ = ros::RosNode::acquire({.name = "telos_joy_suite"});
  }
  void TearDown() override { node_.reset(); }

 private:
  std::shared_ptr<ros::RosNode> node_;
};
[[maybe_unused]] ::testing::Environment* const kRosEnvironment =
    ::testing::AddGlobalTestEnvironment(new RosEnvironment);

// How long the backend waits for the graph (a connection, a message) before it gives up.
constexpr auto kGraphWait = std::chrono::seconds(5);

class RosJoyBackend final : public DeviceBackend {
 public:
  RosJoyBackend()
      : topic_("/telos_test_" + std::to_string(::getpid()) + "_" + std::to_string(++instances_) +
               "/joy"),
        input_(topic_, ros::JoyMapping::parse("device joystick\naxis x 1\naxis y 0\n"
                                              "axis twist 3\nbutton mode 0\n",
                                              "conformance.joy")),
        nh_(std::make_unique<::ros::NodeHandle>()),
        pub_(nh_->advertise<ros::JoyMessage>(topic_, 16)) {
    const auto until = std::chrono::steady_clock::now() + kGraphWait;
    while (pub_.getNumSubscribers() == 0 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    connected_ = pub_.getNumSubscribers() > 0 && input_.wait_for_publisher(5.0);
    EXPECT_TRUE(connected_) << topic_ << ": the publisher and the input did not connect";
  }
  ~RosJoyBackend() override { disconnect(); }
  InputDevice& device() override { return input_; }
  // One Joy message (axes 0..3 = y, x, unused, twist; button 0 = mode), then wait until the
  // input's callback has taken it, so that the next poll sees it.
  void deliver(const InputSample& s) override {
    ros::JoyMessage msg;
    msg.axes = {static_cast<float>(s.y), static_cast<float>(s.x), 0.0F,
                static_cast<float>(s.twist)};
    msg.buttons = {s.mode_button ? 1 : 0};
    pub_.publish(msg);
    ++published_;
    const auto until = std::chrono::steady_clock::now() + kGraphWait;
    while (input_.messages() < published_ && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    EXPECT_EQ(input_.messages(), published_) << topic_ << ": a message did not arrive";
  }
  void disconnect() override { pub_.shutdown(); }

 private:
  static inline int instances_ = 0;
  std::string topic_;
  ros::RosJoyInput input_;
  std::unique_ptr<::ros::NodeHandle> nh_;
  ::ros::Publisher pub_;
  bool connected_ = false;
  std::uint64_t published_ = 0;
};

std::unique_ptr<DeviceBackend> make_ros_joy() {
  if (!ros::ros_master_reachable()) {
    const char* uri = std::getenv("ROS_MASTER_URI");
    ADD_FAILURE() << "no ROS master answers at "
                  << (uri != nullptr ? uri : "(ROS_MASTER_URI unset)")
                  << ": these tests need one on 127.0.0.1 (tools/test.sh and .ci/run start it)";
    return nullptr;
  }
  return std::make_unique<RosJoyBackend>();
}

INSTANTIATE_TEST_SUITE_P(RosJoy, InputDeviceConformance,
                         ::testing::Values(NamedDevice{"ros_joy", make_ros_joy}),
                         conformance_test_name);

}  // namespace
}  // namespace telos::hardware
