#include "telos/hardware/arm_limits.hpp"

#include <algorithm>
#include <cmath>

namespace telos::hardware {
namespace {

// Scales v[begin, begin+3) to Euclidean norm `limit` when longer; returns whether it did.
bool scale_norm(std::array<double, 6>* v, std::size_t begin, double limit) {
  const double n = std::hypot((*v)[begin], (*v)[begin + 1], (*v)[begin + 2]);
  if (n <= limit) return false;
  const double s = limit / n;
  for (std::size_t i = begin; i < begin + 3; ++i) (*v)[i] *= s;
  return true;
}

}  // namespace

SafeCommand make_safe(CommandMode mode, const std::array<double, 6>& velocity, double gripper_rate,
                      const ArmLimits& limits) {
  SafeCommand out;
  const bool finite =
      std::all_of(velocity.begin(), velocity.end(), [](double x) { return std::isfinite(x); }) &&
      std::isfinite(gripper_rate);
  if (!finite) {
    out.flags = command_flags::kNonFinite;
    return out;
  }
  out.velocity = velocity;
  bool clamped = false;
  if (mode == CommandMode::kJoint) {
    double worst = 1.0;
    for (std::size_t i = 0; i < 6; ++i) {
      worst =
          std::max(worst, std::abs(velocity[i]) / limits.max_speed[static_cast<Eigen::Index>(i)]);
    }
    if (worst > 1.0) {
      for (double& v : out.velocity) v /= worst;
      // Division can leave a value a rounding error above its limit; pin it.
      for (std::size_t i = 0; i < 6; ++i) {
        const double limit = limits.max_speed[static_cast<Eigen::Index>(i)];
        out.velocity[i] = std::clamp(out.velocity[i], -limit, limit);
      }
      clamped = true;
    }
  } else {
    clamped = scale_norm(&out.velocity, 0, limits.linear_speed);
    clamped = scale_norm(&out.velocity, 3, limits.angular_speed) || clamped;
  }
  out.gripper_rate = std::clamp(gripper_rate, -limits.gripper_max_rate, limits.gripper_max_rate);
  if (out.gripper_rate != gripper_rate) clamped = true;
  if (clamped) out.flags |= command_flags::kClamped;
  return out;
}

}  // namespace telos::hardware
