#include "telos/models/world/collision_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "telos/core/check.hpp"
#include "telos/models/robot/joint_limits.hpp"

namespace telos::models {

namespace {

constexpr double kUnknown = -std::numeric_limits<double>::infinity();

// |Δq| per joint (the short way round for continuous joints) and |Δc|, as one 7-vector.
Eigen::Matrix<double, 7, 1> segment_size(const ArmState& from, const ArmState& to) {
  Eigen::Matrix<double, 7, 1> m;
  m.head<6>() = joint_difference(to.q, from.q).cwiseAbs();
  m[6] = std::abs(to.gripper - from.gripper);
  return m;
}

// The half-width of body `b`'s projection on the unit axis `n`.
double extent(const ConvexBody& b, const Vec3& n) {
  const Mat3& r = b.pose.linear();
  if (b.kind == ShapeKind::kBox) {
    return b.half.x() * std::abs(n.dot(r.col(0))) + b.half.y() * std::abs(n.dot(r.col(1))) +
           b.half.z() * std::abs(n.dot(r.col(2)));
  }
  const double c = n.dot(r.col(2));
  const double across =
      b.kind == ShapeKind::kCylinder ? b.radius * std::sqrt(std::max(0.0, 1.0 - c * c)) : b.radius;
  return b.half_length * std::abs(c) + across;
}

// The gap between the projections of `a` and `b` on axis `axis` (any length; −∞ when too short
// to have a direction).
double gap(const ConvexBody& a, const ConvexBody& b, const Vec3& axis) {
  const double length = axis.norm();
  if (!(length > 1e-9)) return kUnknown;
  const Vec3 n = axis / length;
  return std::abs(n.dot(b.pose.translation() - a.pose.translation())) - extent(a, n) - extent(b, n);
}

}  // namespace

double separation_along(const ConvexBody& a, const ConvexBody& b, const Vec3& axis) {
  return gap(a, b, axis);
}

double separation_lower_bound(const ConvexBody& a, const ConvexBody& b, const Vec3& hint,
                              Vec3* best_axis) {
  double best = kUnknown;
  const auto consider = [&](const Vec3& axis) {
    const double g = gap(a, b, axis);
    if (g > best) {
      best = g;
      if (best_axis != nullptr) *best_axis = axis;
    }
  };
  consider(hint);
  consider(b.pose.translation() - a.pose.translation());
  const Mat3& ra = a.pose.linear();
  const Mat3& rb = b.pose.linear();
  for (int i = 0; i < 3; ++i) {
    consider(ra.col(i));
    consider(rb.col(i));
    for (int j = 0; j < 3; ++j) consider(ra.col(i).cross(rb.col(j)));
  }
  return best;
}

CollisionPairs::CollisionPairs(const MicoLinkShapes& arm, bool table, std::size_t objects) {
  const BodyMotionRadii radii = arm.motion_radii();
  const auto lever_of = [&](int body) {
    Eigen::Matrix<double, 1, 7> l;
    l.head<6>() = radii.joint[static_cast<std::size_t>(body)].transpose();
    l[6] = radii.gripper[static_cast<std::size_t>(body)];
    return l;
  };
  std::vector<Eigen::Matrix<double, 1, 7>> rows;
  const int scene_slots = (table ? 1 : 0) + static_cast<int>(objects);
  for (int i = 0; i < kArmBodyCount; ++i) {
    for (int s = 0; s < scene_slots; ++s) {
      if (table && s == 0 && i == MicoLinkShapes::kBase) continue;
      pairs_.push_back({i, s, false});
      rows.push_back(lever_of(i));
    }
  }
  for (int a = 0; a < kArmBodyCount; ++a) {
    for (int b = a + 1; b < kArmBodyCount; ++b) {
      if (arm.adjacent(a, b)) continue;
      const int fa = radii.frame[static_cast<std::size_t>(a)];
      const int fb = radii.frame[static_cast<std::size_t>(b)];
      const int inner = std::min(fa, fb);
      const int outer_body = fa >= fb ? a : b;
      Eigen::Matrix<double, 1, 7> l = Eigen::Matrix<double, 1, 7>::Zero();
      // Joints 1 … inner turn both bodies together; the distance sees only the ones after.
      for (int j = inner + 1; j <= 6; ++j) {
        l[j - 1] = radii.joint[static_cast<std::size_t>(outer_body)][j - 1];
      }
      l[6] =
          radii.gripper[static_cast<std::size_t>(a)] + radii.gripper[static_cast<std::size_t>(b)];
      pairs_.push_back({a, b, true});
      rows.push_back(l);
    }
  }
  levers_.resize(static_cast<Eigen::Index>(rows.size()), 7);
  for (std::size_t p = 0; p < rows.size(); ++p) levers_.row(static_cast<Eigen::Index>(p)) = rows[p];
}

CollisionBounds::CollisionBounds(std::size_t pairs)
    : lower_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(pairs), kUnknown)),
      closing_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs))) {}

void CollisionBounds::advance_to(const ArmState& state, const PairLevers& levers) {
  // The same state again (a tick starting where the last one ended): nothing can close.
  if (has_reference_ && state.q == at_.q && state.gripper == at_.gripper) return;
  if (has_reference_) {
    measure(state, levers);
    lower_ -= closing_;
  }
  at_ = state;
  has_reference_ = true;
}

void CollisionBounds::measure(const ArmState& state, const PairLevers& levers) {
  TELOS_CHECK(levers.rows() == lower_.size(), "levers for these bounds");
  TELOS_CHECK(has_reference_, "a reference state to measure from");
  closing_.noalias() = levers * segment_size(at_, state);
}

void CollisionBounds::commit(const ArmState& state) {
  lower_ -= closing_;
  at_ = state;
}

void CollisionBounds::split_closing(int parts) {
  TELOS_CHECK(parts >= 1, "a segment splits into one part or more");
  if (parts > 1) closing_ /= static_cast<double>(parts);
}

void CollisionBounds::clear() {
  lower_.setConstant(kUnknown);
  has_reference_ = false;
}

}  // namespace telos::models
