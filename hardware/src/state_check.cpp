#include "telos/hardware/state_check.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace telos::hardware {

std::string_view state_problem_name(StateProblem problem) {
  switch (problem) {
    case StateProblem::kNone:
      return "none";
    case StateProblem::kNonFinite:
      return "non-finite";
    case StateProblem::kUnknownStatus:
      return "unknown-status";
    case StateProblem::kJointOutOfRange:
      return "joint-out-of-range";
    case StateProblem::kJointSpeed:
      return "joint-speed";
    case StateProblem::kGripper:
      return "gripper-out-of-range";
  }
  return "unknown";
}

StateVerdict check_state(const StatePacket& state, const StateRanges& ranges) {
  for (int j = 0; j < 6; ++j) {
    const auto i = static_cast<std::size_t>(j);
    const double q = state.joint_angle[i];
    const double qd = state.joint_velocity[i];
    if (!std::isfinite(q) || !std::isfinite(qd)) return {StateProblem::kNonFinite, j, q};
    const bool inside = models::kContinuousJoint[i]
                            ? std::abs(q) <= ranges.continuous_bound_rad
                            : q >= ranges.limits.lower(j) - ranges.bounded_tolerance_rad &&
                                  q <= ranges.limits.upper(j) + ranges.bounded_tolerance_rad;
    if (!inside) return {StateProblem::kJointOutOfRange, j, q};
    if (std::abs(qd) > ranges.speed_factor * ranges.limits.max_speed[j]) {
      return {StateProblem::kJointSpeed, j, qd};
    }
  }
  const double g = state.gripper;
  if (!std::isfinite(g)) return {StateProblem::kNonFinite, -1, g};
  if (g < -ranges.gripper_tolerance || g > 1.0 + ranges.gripper_tolerance) {
    return {StateProblem::kGripper, -1, g};
  }
  if ((state.status & ~driver_status::kAll) != 0) {
    return {StateProblem::kUnknownStatus, -1, static_cast<double>(state.status)};
  }
  return {};
}

std::string StateVerdict::describe(const StateRanges& ranges) const {
  std::array<char, 200> text{};
  const std::string_view name = state_problem_name(problem);
  const int n = static_cast<int>(name.size());
  switch (problem) {
    case StateProblem::kJointOutOfRange: {
      const auto i = static_cast<std::size_t>(joint);
      if (models::kContinuousJoint[i]) {
        std::snprintf(text.data(), text.size(), "%.*s: j%d = %.6g rad, beyond +/-%.6g rad", n,
                      name.data(), joint + 1, value, ranges.continuous_bound_rad);
      } else {
        std::snprintf(text.data(), text.size(), "%.*s: j%d = %.6g rad, limits [%.6g, %.6g] rad", n,
                      name.data(), joint + 1, value, ranges.limits.lower(joint),
                      ranges.limits.upper(joint));
      }
      break;
    }
    case StateProblem::kJointSpeed:
      std::snprintf(text.data(), text.size(), "%.*s: j%d at %.6g rad/s, limit %.6g rad/s", n,
                    name.data(), joint + 1, value, ranges.limits.max_speed[joint]);
      break;
    case StateProblem::kGripper:
      std::snprintf(text.data(), text.size(), "%.*s: gripper = %.6g, expected [0, 1]", n,
                    name.data(), value);
      break;
    case StateProblem::kNonFinite:
      std::snprintf(text.data(), text.size(), "%.*s: a NaN or infinite value in a state", n,
                    name.data());
      break;
    case StateProblem::kUnknownStatus:
      std::snprintf(text.data(), text.size(), "%.*s: status bits the protocol does not define", n,
                    name.data());
      break;
    case StateProblem::kNone:
      return std::string(name);
  }
  return text.data();
}

}  // namespace telos::hardware
