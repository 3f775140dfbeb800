#pragma once

#include <cstddef>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/mico_link_shapes.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"

namespace telos::models {

/// One pair of bodies a collision world can check: arm body `arm` against arm body `other`
/// (`self`), or against scene slot `other` (the table first when the scene has one, then the
/// objects in order).
struct TrackedPair {
  int arm = 0;
  int other = 0;
  bool self = false;
};

/// How fast the distance of a pair can shrink, per unit of each joint's and the gripper's
/// motion: row `p` holds `(l_1 … l_6, l_c)` (m per rad, m per unit of closure), so over any
/// joint-space segment with changes Δq, Δc the pair's distance shrinks by at most
/// `Σ_j l_j |Δq_j| + l_c |Δc|`.
using PairLevers = Eigen::Matrix<double, Eigen::Dynamic, 7, Eigen::RowMajor>;

/// Every pair of bodies a collision query can look at, with its levers (immutable model data,
/// built once per scene): each arm body against the table (the base excepted: it stands on it)
/// and every object, and every pair of arm bodies that are not `MicoLinkShapes::adjacent`.
///
/// A scene pair's lever is the arm body's `BodyMotionRadii`: the scene does not move. A self
/// pair's distance does not change when a joint moves both bodies together, so only the joints
/// between them count: those after the frame of the body nearer the base, with the lever of the
/// body farther out, plus both bodies' gripper levers.
class CollisionPairs {
 public:
  /// The pairs of the MICO's bodies `arm` in a scene with a table (or not) and `objects`
  /// objects.
  CollisionPairs(const MicoLinkShapes& arm, bool table, std::size_t objects);

  [[nodiscard]] const std::vector<TrackedPair>& pairs() const { return pairs_; }
  [[nodiscard]] const PairLevers& levers() const { return levers_; }
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }

 private:
  std::vector<TrackedPair> pairs_;
  PairLevers levers_;
};

/// A convex body as distance bounds see it: a box (half extents `half`), or a cylinder or capsule
/// (`radius`, `half_length` along its local z), at `pose` (base frame).
struct ConvexBody {
  ShapeKind kind = ShapeKind::kBox;
  Vec3 half = Vec3::Zero();
  double radius = 0.0;
  double half_length = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// A lower bound (m) on the distance between `a` and `b`, negative when it cannot show them
/// apart. Projected on a unit axis n, a body spans its centre's projection ± its extent
/// `e(n)` (box: Σ h_i |n·R_i|; cylinder: h |n·z| + r sqrt(1 − (n·z)²); capsule: h |n·z| + r),
/// and projection shortens no distance, so every axis gives `|n·(c_b − c_a)| − e_a(n) − e_b(n)`
/// as a lower bound. The largest over the axes tried is returned: `hint` (e.g. the direction
/// between the nearest points a distance solver found; ignored when zero), the centres'
/// direction, both bodies' local axes and their nine cross products. Exact up to rounding when
/// `hint` is the true closest direction, whatever the solver's own distance says.
/// `best_axis`, when given, receives the axis that gave the bound (unchanged when none had a
/// direction).
[[nodiscard]] double separation_lower_bound(const ConvexBody& a, const ConvexBody& b,
                                            const Vec3& hint, Vec3* best_axis = nullptr);

/// The lower bound (m) on the distance between `a` and `b` along one axis (any length): the gap
/// between their projections, as `separation_lower_bound` computes it for each axis it tries; −∞
/// when `axis` is too short to have a direction.
[[nodiscard]] double separation_along(const ConvexBody& a, const ConvexBody& b, const Vec3& axis);

/// Lower bounds on the distances of a world's `CollisionPairs`, valid at one arm state (mutable
/// per-world data, for conservative advancement). A bound comes from an exact distance query
/// and only ever shrinks until the next one: moving the reference state from `a` to `b` lowers
/// every bound by the most its pair can close along the straight joint-space segment a → b. The
/// distances at `b` depend only on `b`, and no point moves farther between the two states than
/// along that segment, so the bounds stay valid whatever path the arm really took. Unknown
/// bounds are −∞.
class CollisionBounds {
 public:
  CollisionBounds() = default;
  /// Unknown bounds for `pairs` pairs.
  explicit CollisionBounds(std::size_t pairs);

  /// Moves the reference to `state`: every bound drops by its pair's closing over the segment
  /// from the current reference (`levers` · (|Δq|, |Δc|)). The first call only sets the
  /// reference. Allocation-free.
  void advance_to(const ArmState& state, const PairLevers& levers);
  /// The closing of every pair over the straight segment from the reference to `state` into
  /// `closing_` (see `closing()`), without moving the reference.
  void measure(const ArmState& state, const PairLevers& levers);
  /// The closings of the last `measure`.
  [[nodiscard]] const Eigen::VectorXd& closing() const { return closing_; }
  /// Moves the reference to `state`, lowering every bound by the last `measure` (which must have
  /// measured the segment to this same `state`), or by its part after `split_closing`.
  void commit(const ArmState& state);
  /// Divides the closings of the last `measure` by `parts`: what each of `parts` equal parts of
  /// the segment closes (the same |Δq_j| and |Δc| each), for committing one part at a time.
  /// @pre `parts >= 1`.
  void split_closing(int parts);

  /// Sets pair `p`'s bound to an exact distance (m) at the reference state.
  void set(std::size_t p, double distance) { lower_[static_cast<Eigen::Index>(p)] = distance; }
  /// The lower bound (m) of pair `p` at the reference state (−∞ when unknown).
  [[nodiscard]] double lower(std::size_t p) const { return lower_[static_cast<Eigen::Index>(p)]; }
  /// Forgets every bound.
  void clear();
  [[nodiscard]] const ArmState& reference() const { return at_; }
  [[nodiscard]] bool has_reference() const { return has_reference_; }
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(lower_.size()); }

 private:
  Eigen::VectorXd lower_;
  Eigen::VectorXd closing_;
  ArmState at_;
  bool has_reference_ = false;
};

}  // namespace telos::models
