#include "telos/hardware/ros/ros_rig_backend.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "telos/hardware/ros/joy_mapping.hpp"
#include "telos/hardware/ros/ros_joy_input.hpp"
#include "telos/hardware/ros/ros_robot_link.hpp"

namespace telos::hardware::ros {
namespace {

constexpr double kConnectTimeoutS = 10.0;  // the driver / the joy publisher, s

class Backend final : public RosRigBackend {
 public:
  std::string robot_prefix(const std::string& url) const override {
    return parse_ros_robot_url(url);
  }
  bool joy_mapping_is_joystick(const std::string& path) const override {
    return JoyMapping::load(path).kind == InputDeviceKind::kJoystick;
  }
  std::unique_ptr<RobotLink> connect_robot(const std::string& prefix, double dt_s,
                                           bool quiet) const override {
    RosLinkOptions options;
    options.prefix = prefix;
    options.dt_s = dt_s;
    auto link = std::make_unique<RosRobotLink>(options);
    if (!link->wait_for_driver(kConnectTimeoutS) && !quiet) {
      std::printf("ros: the driver at %s did not connect within %.0f s\n", prefix.c_str(),
                  kConnectTimeoutS);
    }
    return link;
  }
  std::unique_ptr<InputDevice> connect_joy(const std::string& topic, const std::string& map,
                                           bool quiet) const override {
    auto joy = std::make_unique<RosJoyInput>(topic, JoyMapping::load(map));
    if (!joy->wait_for_publisher(kConnectTimeoutS) && !quiet) {
      std::printf("ros: nothing publishes on %s yet\n", topic.c_str());
    }
    return joy;
  }
  std::string report_json(const RobotLink& link) const override {
    const auto* ros = dynamic_cast<const RosRobotLink*>(&link);
    return ros != nullptr ? ros->report_json() : std::string();
  }
  std::vector<std::string> notes(const RobotLink& link) const override {
    std::vector<std::string> out;
    const auto* ros = dynamic_cast<const RosRobotLink*>(&link);
    if (ros == nullptr) return out;
    const RosLinkReport r = ros->report();
    if (r.master_lost) out.emplace_back("ros: the master stopped answering");
    if (r.driver_gone) out.emplace_back("ros: the driver disconnected");
    return out;
  }
};

}  // namespace

const RosRigBackend& rig_backend() {
  static const Backend backend;
  return backend;
}

}  // namespace telos::hardware::ros
