#include "telos/hardware/hil_rig.hpp"

#include <array>
#include <nlohmann/json.hpp>
#include <string_view>
#include <utility>

#include "telos/core/input_error.hpp"
#include "telos/hardware/evdev_input.hpp"
#include "telos/hardware/evdev_mapping.hpp"
#include "telos/hardware/recorded_input.hpp"
#include "telos/hardware/udp_robot_link.hpp"
#include "telos/models/world/collision_module.hpp"

namespace telos::hardware {
namespace {

const RosRigBackend* g_ros_rig = nullptr;

bool is_ros(const std::string& name) { return name.starts_with("ros:"); }

}  // namespace

bool needs_ros(const HilRigRequest& request) {
  return is_ros(request.robot) || (is_ros(request.input) && request.input.size() > 4);
}

void register_ros_rig(const RosRigBackend* backend) { g_ros_rig = backend; }

const RosRigBackend* ros_rig() { return g_ros_rig; }

HilRig::HilRig(HilRigRequest request) : request_(std::move(request)) {
  if (needs_ros(request_) && g_ros_rig == nullptr) {
    throw InputError({is_ros(request_.robot) ? request_.robot : request_.input},
                     "this program was built without the ROS 1 bridge (the ROS 1 packages were "
                     "not found at configure time; see docs/ros.md)");
  }
  if (is_ros(request_.robot)) {
    ros_prefix_ = g_ros_rig->robot_prefix(request_.robot);
  } else {
    (void)parse_udp_url(request_.robot);  // checked now, used at connect
  }
  // The collision module now, not on the first tick that needs an exact answer: a load inside
  // the paced loop would stall it, and a missing module must stop the run before the arm moves.
  (void)models::CollisionModule::narrowphase();
  choose_input();
  if (input_kind_ == InputKind::kEvdev) {
    EvdevMapping mapping = EvdevMapping::load(request_.map);
    check_kind(mapping.kind == InputDeviceKind::kJoystick);
    input_.device =
        std::make_unique<EvdevInput>(EvdevInput::open(input_where_, std::move(mapping)));
  } else if (input_kind_ == InputKind::kLog) {
    input_.device =
        std::make_unique<RecordedInput>(RecordedInput::load(input_where_, request_.dt_s));
  } else if (input_kind_ == InputKind::kRos) {
    check_kind(g_ros_rig->joy_mapping_is_joystick(request_.map));
  }
}

HilRig::~HilRig() = default;

void HilRig::choose_input() {
  const std::string& input = request_.input;
  if (input.starts_with("log:") && input.size() > 4) {
    if (!request_.map.empty()) {
      throw InputError({"--map"}, "a recorded device log (--input log:FILE) needs no --map");
    }
    input_kind_ = InputKind::kLog;
    input_where_ = input.substr(4);
    return;
  }
  if (input == "sim") {
    if (!request_.map.empty()) {
      throw InputError({"--map"},
                       "a mapping file needs --input evdev:/dev/input/eventN or ros:TOPIC");
    }
    return;
  }
  constexpr std::array<std::pair<std::string_view, InputKind>, 2> kPrefixes{
      {{"evdev:", InputKind::kEvdev}, {"ros:", InputKind::kRos}}};
  for (const auto& [prefix, kind] : kPrefixes) {
    if (input.starts_with(prefix) && input.size() > prefix.size()) {
      if (request_.map.empty()) {
        throw InputError({"--input"}, "--input " + std::string(prefix) + "... needs --map MAPFILE");
      }
      input_kind_ = kind;
      input_where_ = input.substr(prefix.size());
      return;
    }
  }
  throw InputError({"--input"},
                   "expected 'sim', 'evdev:/dev/input/eventN', 'ros:TOPIC' or 'log:FILE', got '" +
                       input + "'");
}

void HilRig::check_kind(bool joystick) const {
  if (joystick != request_.joystick) {
    throw InputError({request_.map}, std::string("the mapping is for a ") +
                                         (joystick ? "joystick" : "sip-n-puff") +
                                         " but the scenario's interface is " +
                                         request_.interface_name);
  }
}

void HilRig::connect() {
  if (link_) return;
  if (!ros_prefix_.empty()) {
    link_ = g_ros_rig->connect_robot(ros_prefix_, request_.dt_s, request_.quiet);
  } else {
    UdpLinkOptions udp;
    udp.driver = parse_udp_url(request_.robot);
    link_ = std::make_unique<UdpRobotLink>(udp);
  }
  if (input_kind_ == InputKind::kRos) {
    input_.device = g_ros_rig->connect_joy(input_where_, request_.map, request_.quiet);
  }
}

RobotLink& HilRig::link() { return *link_; }

const RobotLink& HilRig::link() const { return *link_; }

std::string HilRig::timing_json(const HilResult& run) const {
  const std::string report =
      link_ && g_ros_rig != nullptr ? g_ros_rig->report_json(*link_) : std::string();
  if (report.empty()) return run.to_json();
  nlohmann::json j = nlohmann::json::parse(run.to_json());
  j["ros"] = nlohmann::json::parse(report);
  return j.dump();
}

std::vector<std::string> HilRig::link_notes() const {
  if (!link_ || g_ros_rig == nullptr) return {};
  return g_ros_rig->notes(*link_);
}

}  // namespace telos::hardware
