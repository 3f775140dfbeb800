#include "telos/hardware/ros/ros_robot_link.hpp"

#include <kinova_msgs/FingerPosition.h>
#include <kinova_msgs/JointVelocity.h>
#include <kinova_msgs/PoseVelocity.h>
#include <ros/ros.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "telos/core/input_error.hpp"
#include "telos/hardware/ros/kinova_units.hpp"
#include "telos/hardware/ros/message_allocator.hpp"
#include "telos/hardware/ros/ros_node.hpp"

namespace telos::hardware::ros {
namespace {

std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool graph_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '/';
}

}  // namespace

std::string parse_ros_robot_url(std::string_view url) {
  constexpr std::string_view kScheme = "ros:";
  if (!url.starts_with(kScheme)) {
    throw InputError(InputLocation(std::string(url)),
                     "expected ros:PREFIX (the kinova-ros driver's namespace, e.g. "
                     "ros:m1n6s200_driver)");
  }
  std::string_view prefix = url.substr(kScheme.size());
  if (prefix.empty()) prefix = "m1n6s200_driver";
  const bool valid = std::all_of(prefix.begin(), prefix.end(), graph_name_char) &&
                     prefix.find("//") == std::string_view::npos && prefix.back() != '/' &&
                     !(prefix.front() >= '0' && prefix.front() <= '9');
  if (!valid) {
    throw InputError(InputLocation(std::string(url)),
                     "expected a ROS graph name after 'ros:' (letters, digits, '_' and '/', not "
                     "starting with a digit), got '" +
                         std::string(prefix) + "'");
  }
  return prefix.front() == '/' ? std::string(prefix) : "/" + std::string(prefix);
}

struct RosRobotLink::Impl {
  RosLinkOptions options;
  std::shared_ptr<RosNode> node;  // first: outlives the handles below
  std::unique_ptr<::ros::NodeHandle> nh;
  ::ros::Publisher joint_pub;
  ::ros::Publisher cartesian_pub;
  ::ros::Subscriber state_sub;
  ::ros::Subscriber finger_sub;
  kinova_msgs::JointVelocity joint_msg;
  kinova_msgs::PoseVelocity cartesian_msg;

  // Written by subscriber callbacks (spinner thread), read by `poll`: under `mutex`.
  mutable std::mutex mutex;
  std::array<double, 6> received_q{};
  std::uint64_t received_count = 0;
  std::int64_t received_ns = 0;
  std::int64_t previous_received_ns = 0;
  std::optional<double> measured_gripper;
  RosLinkReport shared_report;  // joint_states, malformed, finger_positions, max gap
  std::string scratch_why;
  std::array<std::string_view, 32> names{};  // views of the newest message's joint names

  // The tick thread's own state.
  std::uint64_t used_count = 0;
  bool have_state = false;
  std::array<double, 6> q{};
  double gripper = 0.0;
  std::int64_t last_real_ns = 0;
  bool have_command = false;
  CommandPacket last_command;
  std::uint32_t sequence = 0;
  bool had_publisher = false;
  bool had_joint_subscriber = false;
  bool had_cartesian_subscriber = false;
  bool driver_gone = false;
  bool master_lost = false;
  std::uint64_t predicted = 0;
  std::uint64_t zeroed = 0;
  LinkCounters counters;

  void on_joint_state(const JointStateMessage::ConstPtr& msg) {
    const std::int64_t t = now_ns();
    std::lock_guard lock(mutex);
    ++shared_report.joint_states;
    const std::size_t n = std::min(msg->name.size(), names.size());
    for (std::size_t i = 0; i < n; ++i) names[i] = std::string_view(msg->name[i]);
    const auto order = find_arm_joints(std::span(names.data(), n), &scratch_why);
    if (msg->name.size() > names.size()) {
      ++shared_report.malformed_joint_states;
      return;
    }
    const auto angles = order ? joint_angles_from_driver(
                                    std::span(msg->position.data(), msg->position.size()), *order)
                              : std::optional<std::array<double, 6>>{};
    if (!angles) {
      ++shared_report.malformed_joint_states;
      return;
    }
    if (received_count > 0) {
      shared_report.max_feedback_gap_s =
          std::max(shared_report.max_feedback_gap_s, 1e-9 * static_cast<double>(t - received_ns));
    }
    received_q = *angles;
    received_ns = t;
    if (received_count == 0) shared_report.first_state_stamp_s = msg->header.stamp.toSec();
    shared_report.last_state_stamp_s = msg->header.stamp.toSec();
    ++received_count;
  }

  void on_finger_position(const kinova_msgs::FingerPosition::ConstPtr& msg) {
    std::lock_guard lock(mutex);
    ++shared_report.finger_positions;
    const auto g = gripper_from_fingers(msg->finger1, msg->finger2, options.finger_max_turn);
    if (g) measured_gripper = g;
  }

  [[nodiscard]] bool unreachable() const { return driver_gone || master_lost; }

  // The driver is gone when its joint_state publisher unregistered, or when the connection of
  // its command subscriber dropped (a killed node: roscpp keeps retrying the subscriber side,
  // but the publisher side drops the link at once).
  void check_peers() {
    const auto watch = [this](std::uint32_t count, bool& had) {
      if (count > 0) {
        had = true;
      } else if (had) {
        driver_gone = true;
      }
    };
    watch(state_sub.getNumPublishers(), had_publisher);
    watch(joint_pub.getNumSubscribers(), had_joint_subscriber);
    watch(cartesian_pub.getNumSubscribers(), had_cartesian_subscriber);
    if (!node->master_alive()) master_lost = true;
  }
};

RosRobotLink::RosRobotLink(RosLinkOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.options = std::move(options);
  if (!(s.options.dt_s > 0.0) || !(s.options.feedback_timeout_s > 0.0) ||
      !(s.options.finger_max_turn > 0.0)) {
    throw InputError(InputLocation("ros:" + s.options.prefix),
                     "expected dt_s, feedback_timeout_s and finger_max_turn > 0");
  }
  s.node = RosNode::acquire();
  s.nh = std::make_unique<::ros::NodeHandle>(s.options.prefix);
  s.joint_pub = s.nh->advertise<kinova_msgs::JointVelocity>("in/joint_velocity", 4);
  s.cartesian_pub = s.nh->advertise<kinova_msgs::PoseVelocity>("in/cartesian_velocity", 4);
  const auto hints = ::ros::TransportHints().tcpNoDelay();
  s.state_sub = s.nh->subscribe("out/joint_state", 4, &Impl::on_joint_state, impl_.get(), hints);
  s.finger_sub =
      s.nh->subscribe("out/finger_position", 4, &Impl::on_finger_position, impl_.get(), hints);
  s.scratch_why.reserve(64);
}

RosRobotLink::~RosRobotLink() {
  // Publishing is asynchronous: give the final stop commands time to leave before the
  // publishers go away.
  if (impl_->have_command && !impl_->master_lost) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  impl_->state_sub.shutdown();
  impl_->finger_sub.shutdown();
  impl_->joint_pub.shutdown();
  impl_->cartesian_pub.shutdown();
}

bool RosRobotLink::wait_for_driver(double timeout_s) {
  Impl& s = *impl_;
  const std::int64_t until = now_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  while (true) {
    std::uint64_t received = 0;
    {
      std::lock_guard lock(s.mutex);
      received = s.received_count;
    }
    if (received > 0 && s.joint_pub.getNumSubscribers() > 0 &&
        s.cartesian_pub.getNumSubscribers() > 0) {
      return true;
    }
    if (now_ns() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

bool RosRobotLink::send(const CommandPacket& command) {
  Impl& s = *impl_;
  s.check_peers();
  CommandPacket c = command;
  if (s.unreachable()) {
    const bool moving = c.gripper_rate != 0.0 || std::any_of(c.velocity.begin(), c.velocity.end(),
                                                             [](double v) { return v != 0.0; });
    if (moving) ++s.zeroed;
    c.velocity = {};
    c.gripper_rate = 0.0;
  }
  if (c.mode == CommandMode::kJoint) {
    const KinovaJointVelocity v = to_kinova_joint_velocity(c.velocity);
    s.joint_msg.joint1 = v[0];
    s.joint_msg.joint2 = v[1];
    s.joint_msg.joint3 = v[2];
    s.joint_msg.joint4 = v[3];
    s.joint_msg.joint5 = v[4];
    s.joint_msg.joint6 = v[5];
    s.joint_msg.joint7 = v[6];
    s.joint_pub.publish(s.joint_msg);
  } else {
    const KinovaPoseVelocity v = to_kinova_pose_velocity(c.velocity);
    s.cartesian_msg.twist_linear_x = v[0];
    s.cartesian_msg.twist_linear_y = v[1];
    s.cartesian_msg.twist_linear_z = v[2];
    s.cartesian_msg.twist_angular_x = v[3];
    s.cartesian_msg.twist_angular_y = v[4];
    s.cartesian_msg.twist_angular_z = v[5];
    s.cartesian_pub.publish(s.cartesian_msg);
  }
  ++s.counters.commands_sent;
  s.last_command = c;
  s.have_command = true;
  return true;
}

std::optional<StatePacket> RosRobotLink::poll() {
  Impl& s = *impl_;
  const std::int64_t t = now_ns();
  bool real = false;
  std::optional<double> measured_gripper;
  {
    std::lock_guard lock(s.mutex);
    if (s.received_count != s.used_count) {
      s.used_count = s.received_count;
      s.q = s.received_q;
      s.last_real_ns = s.received_ns;
      real = true;
    }
    measured_gripper = s.measured_gripper;
    s.counters.states.datagrams = s.shared_report.joint_states;
    s.counters.states.malformed_total = s.shared_report.malformed_joint_states;
  }
  s.check_peers();
  if (s.unreachable()) return std::nullopt;
  const bool joint_mode = s.have_command && s.last_command.mode == CommandMode::kJoint;
  if (real) {
    s.have_state = true;
    ++s.counters.states.accepted;
  } else {
    if (!s.have_state || !s.options.predict) return std::nullopt;
    if (1e-9 * static_cast<double>(t - s.last_real_ns) > s.options.feedback_timeout_s) {
      return std::nullopt;
    }
    // Between messages: the arm held the newest command over the tick since the last poll.
    if (joint_mode) {
      s.q = predict_joints(s.q, s.last_command.velocity, s.options.dt_s, s.options.limits);
    }
    ++s.predicted;
  }
  if (s.have_command) {
    s.gripper = std::clamp(s.gripper + s.last_command.gripper_rate * s.options.dt_s, 0.0, 1.0);
  }
  StatePacket p;
  p.sequence = ++s.sequence;
  p.command_sequence = s.have_command ? s.last_command.sequence : 0;
  p.tick_echo = s.have_command ? s.last_command.tick : -1;
  p.joint_angle = s.q;
  if (joint_mode) p.joint_velocity = s.last_command.velocity;
  p.gripper =
      s.options.gripper == GripperSource::kCommanded ? s.gripper : measured_gripper.value_or(0.0);
  if (s.have_command && (s.last_command.flags & command_flags::kStop) != 0) {
    p.status |= driver_status::kStopped;
  }
  return p;
}

const LinkCounters& RosRobotLink::counters() const { return impl_->counters; }

bool RosRobotLink::peer_unreachable() const { return impl_->unreachable(); }

std::string RosRobotLink::describe() const {
  return "ros:" + impl_->options.prefix + " (master " + impl_->node->master_uri() + ")";
}

RosLinkReport RosRobotLink::report() const {
  const Impl& s = *impl_;
  RosLinkReport r;
  {
    std::lock_guard lock(s.mutex);
    r = s.shared_report;
  }
  r.predicted_states = s.predicted;
  r.zeroed_commands = s.zeroed;
  r.driver_gone = s.driver_gone;
  r.master_lost = s.master_lost;
  return r;
}

std::string RosRobotLink::report_json() const {
  const RosLinkReport r = report();
  nlohmann::json j;
  j["prefix"] = impl_->options.prefix;
  j["master"] = impl_->node->master_uri();
  j["joint_states"] = r.joint_states;
  j["malformed_joint_states"] = r.malformed_joint_states;
  j["finger_positions"] = r.finger_positions;
  j["predicted_states"] = r.predicted_states;
  j["zeroed_commands"] = r.zeroed_commands;
  j["max_feedback_gap_s"] = r.max_feedback_gap_s;
  j["driver_gone"] = r.driver_gone;
  j["master_lost"] = r.master_lost;
  j["feedback_timeout_s"] = impl_->options.feedback_timeout_s;
  j["predict"] = impl_->options.predict;
  j["gripper"] =
      impl_->options.gripper == GripperSource::kCommanded ? "commanded" : "finger-position";
  return j.dump();
}

}  // namespace telos::hardware::ros
