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
  group_by_clock(rows);
}

void CollisionPairs::group_by_clock(const std::vector<Eigen::Matrix<double, 1, 7>>& rows) {
  std::vector<Eigen::Matrix<double, 1, 7>> clocks;
  clock_of_.resize(rows.size());
  for (std::size_t p = 0; p < rows.size(); ++p) {
    const auto same = std::find(clocks.begin(), clocks.end(), rows[p]);
    clock_of_[p] = static_cast<std::size_t>(same - clocks.begin());
    if (same == clocks.end()) clocks.push_back(rows[p]);
  }
  clock_levers_.resize(static_cast<Eigen::Index>(clocks.size()), 7);
  for (std::size_t c = 0; c < clocks.size(); ++c) {
    clock_levers_.row(static_cast<Eigen::Index>(c)) = clocks[c];
  }
  clock_start_.assign(clocks.size() + 1, 0);
  for (const std::size_t c : clock_of_) ++clock_start_[c + 1];
  for (std::size_t c = 0; c < clocks.size(); ++c) clock_start_[c + 1] += clock_start_[c];
  clock_pairs_.resize(rows.size());
  std::vector<std::size_t> next(clock_start_.begin(), clock_start_.end() - 1);
  for (std::size_t p = 0; p < rows.size(); ++p) clock_pairs_[next[clock_of_[p]]++] = p;
}

CollisionBounds::CollisionBounds(const CollisionPairs& pairs)
    : pairs_(&pairs),
      clock_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs.clock_count()))),
      closing_(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs.clock_count()))),
      zero_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(pairs.size()), kUnknown)),
      least_(Eigen::VectorXd::Constant(static_cast<Eigen::Index>(pairs.clock_count()), kUnknown)),
      watched_(pairs.size(), 1),
      stale_(pairs.clock_count(), 1) {
  within_.reserve(pairs.size());
}

void CollisionBounds::advance_to(const ArmState& state) {
  // The same state again (a tick starting where the last one ended): nothing can close.
  if (has_reference_ && state.q == at_.q && state.gripper == at_.gripper) return;
  if (has_reference_) {
    measure(state);
    clock_ += closing_;
  }
  at_ = state;
  has_reference_ = true;
}

void CollisionBounds::measure(const ArmState& state) {
  TELOS_CHECK(pairs_ != nullptr, "bounds over a set of pairs");
  TELOS_CHECK(has_reference_, "a reference state to measure from");
  closing_.noalias() = pairs_->clock_levers() * segment_size(at_, state);
}

void CollisionBounds::commit(const ArmState& state) {
  clock_ += closing_;
  at_ = state;
}

void CollisionBounds::split_closing(int parts) {
  TELOS_CHECK(parts >= 1, "a segment splits into one part or more");
  if (parts > 1) closing_ /= static_cast<double>(parts);
}

void CollisionBounds::set(std::size_t p, double distance) {
  const Eigen::Index c = clock_index(p);
  const double zero = clock_[c] + distance;
  zero_[static_cast<Eigen::Index>(p)] = zero;
  // A lower z_p can only lower the least; a higher one may have been it.
  if (watched_[p] != 0 && stale_[static_cast<std::size_t>(c)] == 0) {
    if (zero < least_[c]) {
      least_[c] = zero;
    } else {
      stale_[static_cast<std::size_t>(c)] = 1;
    }
  }
}

void CollisionBounds::watch(std::size_t p, bool watched) {
  const std::uint8_t w = watched ? 1 : 0;
  if (watched_[p] == w) return;
  watched_[p] = w;
  stale_[pairs_->clock_of(p)] = 1;
}

double CollisionBounds::least_zero(std::size_t c) {
  const auto i = static_cast<Eigen::Index>(c);
  if (stale_[c] != 0) {
    double least = std::numeric_limits<double>::infinity();
    for (const std::size_t* p = pairs_->clock_pairs_begin(c); p != pairs_->clock_pairs_end(c);
         ++p) {
      if (watched_[*p] != 0) least = std::min(least, zero_[static_cast<Eigen::Index>(*p)]);
    }
    least_[i] = least;
    stale_[c] = 0;
  }
  return least_[i];
}

double CollisionBounds::least_after_closing() {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t c = 0; c < pairs_->clock_count(); ++c) {
    const auto i = static_cast<Eigen::Index>(c);
    least = std::min(least, least_zero(c) - (clock_[i] + closing_[i]));
  }
  return least;
}

const std::vector<std::size_t>& CollisionBounds::pairs_within(double margin) {
  within_.clear();
  for (std::size_t c = 0; c < pairs_->clock_count(); ++c) {
    const double t = clock_[static_cast<Eigen::Index>(c)];
    // Every watched pair of the clock is above the margin: none to look at.
    if (least_zero(c) - t > margin) continue;
    for (const std::size_t* p = pairs_->clock_pairs_begin(c); p != pairs_->clock_pairs_end(c);
         ++p) {
      if (watched_[*p] != 0 && !(zero_[static_cast<Eigen::Index>(*p)] - t > margin)) {
        within_.push_back(*p);
      }
    }
  }
  return within_;
}

void CollisionBounds::clear() {
  clock_.setZero();
  zero_.setConstant(kUnknown);
  std::fill(stale_.begin(), stale_.end(), std::uint8_t{1});
  has_reference_ = false;
}

}  // namespace telos::models
