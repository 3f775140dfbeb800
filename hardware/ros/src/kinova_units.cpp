#include "telos/hardware/ros/kinova_units.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace telos::hardware::ros {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// docs/robot.md, "Joints, limits, gripper": joints 1, 4, 5, 6 are continuous, 2 and 3 bounded.
constexpr std::array<bool, 6> kContinuous = {true, false, false, true, true, true};

double wrap(double a) {
  double w = std::fmod(a, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;
}

}  // namespace

KinovaJointVelocity to_kinova_joint_velocity(const std::array<double, 6>& qdot) {
  KinovaJointVelocity v{};
  for (std::size_t i = 0; i < 6; ++i) v[i] = static_cast<float>(qdot[i] * kRadToDeg);
  return v;
}

KinovaPoseVelocity to_kinova_pose_velocity(const std::array<double, 6>& twist) {
  KinovaPoseVelocity v{};
  for (std::size_t i = 0; i < 6; ++i) v[i] = static_cast<float>(twist[i]);
  return v;
}

std::string robot_name(std::string_view prefix) {
  while (!prefix.empty() && prefix.front() == '/') prefix.remove_prefix(1);
  constexpr std::string_view kSuffix = "_driver";
  if (prefix.size() > kSuffix.size() && prefix.ends_with(kSuffix)) {
    prefix.remove_suffix(kSuffix.size());
  }
  return std::string(prefix);
}

std::optional<JointOrder> find_arm_joints(std::span<const std::string_view> names,
                                          std::string* why) {
  JointOrder order;
  if (names.empty()) {
    for (int i = 0; i < 6; ++i) order.index[static_cast<std::size_t>(i)] = i;
    return order;
  }
  order.index.fill(-1);
  for (std::size_t n = 0; n < names.size(); ++n) {
    const std::string_view name = names[n];
    // "<robot>_joint_<i>", i in 1..6; finger joints ("joint_finger_1") do not match.
    if (name.size() < 7) continue;
    const char digit = name.back();
    if (digit < '1' || digit > '6') continue;
    if (name.substr(name.size() - 7, 6) != "joint_") continue;
    auto& slot = order.index[static_cast<std::size_t>(digit - '1')];
    if (slot >= 0) {
      if (why != nullptr) *why = "joint " + std::string(1, digit) + " named twice";
      return std::nullopt;
    }
    slot = static_cast<int>(n);
  }
  for (int i = 0; i < 6; ++i) {
    if (order.index[static_cast<std::size_t>(i)] < 0) {
      if (why != nullptr) *why = "no joint named '*joint_" + std::to_string(i + 1) + "'";
      return std::nullopt;
    }
  }
  return order;
}

std::optional<std::array<double, 6>> joint_angles_from_driver(std::span<const double> positions,
                                                              const JointOrder& order) {
  std::array<double, 6> q{};
  for (std::size_t i = 0; i < 6; ++i) {
    const int at = order.index[i];
    if (at < 0 || static_cast<std::size_t>(at) >= positions.size()) return std::nullopt;
    const double v = positions[static_cast<std::size_t>(at)];
    if (!std::isfinite(v)) return std::nullopt;
    q[i] = kContinuous[i] ? wrap(v) : v;
  }
  return q;
}

std::optional<double> gripper_from_fingers(double finger1, double finger2, double finger_max_turn) {
  if (!std::isfinite(finger1) || !std::isfinite(finger2) || !(finger_max_turn > 0.0)) {
    return std::nullopt;
  }
  return std::clamp(0.5 * (finger1 + finger2) / finger_max_turn, 0.0, 1.0);
}

std::array<double, 6> predict_joints(const std::array<double, 6>& q,
                                     const std::array<double, 6>& qdot, double dt_s,
                                     const ArmLimits& limits) {
  std::array<double, 6> next{};
  for (std::size_t i = 0; i < 6; ++i) {
    const double v = q[i] + qdot[i] * dt_s;
    next[i] = kContinuous[i] ? wrap(v)
                             : std::clamp(v, limits.lower(static_cast<int>(i)),
                                          limits.upper(static_cast<int>(i)));
  }
  return next;
}

}  // namespace telos::hardware::ros
