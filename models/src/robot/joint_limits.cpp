#include "telos/models/robot/joint_limits.hpp"

#include <cmath>
#include <limits>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

double JointLimits::lower(int i) const {
  TELOS_CHECK(i >= 0 && i < 6, "joint index out of range");
  if (i == 1) return j2_min;
  if (i == 2) return j3_min;
  return -std::numeric_limits<double>::infinity();
}

double JointLimits::upper(int i) const {
  TELOS_CHECK(i >= 0 && i < 6, "joint index out of range");
  if (i == 1) return j2_max;
  if (i == 2) return j3_max;
  return std::numeric_limits<double>::infinity();
}

bool JointLimits::within(const Joints& q) const {
  if (!q.allFinite()) return false;
  return q[1] >= j2_min && q[1] <= j2_max && q[2] >= j3_min && q[2] <= j3_max;
}

double wrap_angle(double angle) {
  // fmod is exact, and an angle already in [0, 2π) is its own remainder: the same bits without
  // the division (the common case: a joint that moved a little within its turn).
  if (angle >= 0.0 && angle < kTwoPi) return angle;
  double w = std::fmod(angle, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  // fmod of a tiny negative number plus 2π rounds to 2π itself.
  if (w >= kTwoPi) w = 0.0;
  return w;
}

double wrap_difference(double angle) {
  const double shifted = angle + std::numbers::pi;
  if (shifted >= 0.0 && shifted < kTwoPi) return shifted - std::numbers::pi;  // as in wrap_angle
  double w = std::fmod(shifted, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  if (w >= kTwoPi) w = 0.0;
  return w - std::numbers::pi;
}

Joints wrap_joints(const Joints& q) {
  Joints w = q;
  for (int i = 0; i < 6; ++i) {
    if (kContinuousJoint[static_cast<std::size_t>(i)]) w[i] = wrap_angle(q[i]);
  }
  return w;
}

Joints joint_difference(const Joints& to, const Joints& from) {
  Joints d = to - from;
  for (int i = 0; i < 6; ++i) {
    if (kContinuousJoint[static_cast<std::size_t>(i)]) d[i] = wrap_difference(d[i]);
  }
  return d;
}

Joints interpolate_joints(const Joints& from, const Joints& to, double fraction) {
  return wrap_joints(from + fraction * joint_difference(to, from));
}

}  // namespace telos::models
