#pragma once

#include <cstddef>
#include <cstdint>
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
///
/// Pairs with the same levers close alike over every motion: they share a *clock*, one row of
/// `clock_levers()` (every arm body's pairs with the scene share one; self pairs share one per
/// outer body and inner frame). Bounds kept per clock cost a product per clock, not per pair.
class CollisionPairs {
 public:
  /// The pairs of the MICO's bodies `arm` in a scene with a table (or not) and `objects`
  /// objects.
  CollisionPairs(const MicoLinkShapes& arm, bool table, std::size_t objects);

  [[nodiscard]] const std::vector<TrackedPair>& pairs() const { return pairs_; }
  [[nodiscard]] const PairLevers& levers() const { return levers_; }
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }

  /// The distinct rows of `levers()`, one per clock, in the order their first pair comes.
  [[nodiscard]] const PairLevers& clock_levers() const { return clock_levers_; }
  [[nodiscard]] std::size_t clock_count() const {
    return static_cast<std::size_t>(clock_levers_.rows());
  }
  /// Pair `p`'s clock: the row of `clock_levers()` equal to its row of `levers()`.
  [[nodiscard]] std::size_t clock_of(std::size_t p) const { return clock_of_[p]; }
  /// The pairs of clock `c`, by increasing index.
  [[nodiscard]] const std::size_t* clock_pairs_begin(std::size_t c) const {
    return clock_pairs_.data() + clock_start_[c];
  }
  [[nodiscard]] const std::size_t* clock_pairs_end(std::size_t c) const {
    return clock_pairs_.data() + clock_start_[c + 1];
  }

 private:
  // Fills the clocks from the pairs' lever rows.
  void group_by_clock(const std::vector<Eigen::Matrix<double, 1, 7>>& rows);

  std::vector<TrackedPair> pairs_;
  PairLevers levers_;
  PairLevers clock_levers_;
  std::vector<std::size_t> clock_of_;
  // The pairs grouped by clock: clock c's are clock_pairs_[clock_start_[c] … clock_start_[c+1]).
  std::vector<std::size_t> clock_start_;
  std::vector<std::size_t> clock_pairs_;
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
///
/// Nothing is paid per pair for a motion. Each clock `c` of the pairs accumulates the closing
/// of its levers over every segment the reference has moved along, `t_c` (m, never
/// decreasing); a pair keeps only `z_p`, the value of its clock's `t_c` at which its bound
/// reaches zero (`t_c` at its last exact query plus the distance then). Its bound is
/// `z_p − t_c`: the distance of the query less everything its levers allow it to have closed
/// since, the same as subtracting each segment's closing from the pair in turn. Per clock the
/// bounds keep the least `z_p` of the *watched* pairs, so the least bound of a clock's watched
/// pairs is one subtraction, and a motion that leaves every clock's least bound above a margin
/// is shown free in one product and one comparison per clock. (Floating-point subtraction is
/// monotone, so the least `z_p − t` is `min z_p − t` exactly.)
class CollisionBounds {
 public:
  CollisionBounds() = default;
  /// Unknown bounds for the pairs of `pairs`, every pair watched, no reference yet.
  /// @pre `pairs` outlives these bounds and every copy of them (a `CollisionModel` holds it).
  explicit CollisionBounds(const CollisionPairs& pairs);

  /// Moves the reference to `state`: every bound drops by its pair's closing over the segment
  /// from the current reference (`levers` · (|Δq|, |Δc|)). The first call only sets the
  /// reference. Allocation-free.
  void advance_to(const ArmState& state);
  /// The closing of every clock over the straight segment from the reference to `state` into
  /// `closing()`, without moving the reference.
  void measure(const ArmState& state);
  /// The closings of the last `measure`, per clock (m).
  [[nodiscard]] const Eigen::VectorXd& closing() const { return closing_; }
  /// Moves the reference to `state`, lowering every bound by the last `measure` (which must have
  /// measured the segment to this same `state`), or by its part after `split_closing`.
  void commit(const ArmState& state);
  /// Divides the closings of the last `measure` by `parts`: what each of `parts` equal parts of
  /// the segment closes (the same |Δq_j| and |Δc| each), for committing one part at a time.
  /// @pre `parts >= 1`.
  void split_closing(int parts);

  /// Sets pair `p`'s bound to an exact distance (m) at the reference state.
  void set(std::size_t p, double distance);
  /// The lower bound (m) of pair `p` at the reference state (−∞ when unknown).
  [[nodiscard]] double lower(std::size_t p) const {
    return zero_[static_cast<Eigen::Index>(p)] - clock_[clock_index(p)];
  }
  /// Whether pair `p` counts for `least_after_closing` and `pairs_within` (all do at first).
  void watch(std::size_t p, bool watched);
  [[nodiscard]] bool watched(std::size_t p) const { return watched_[p] != 0; }
  /// The least bound over the watched pairs once the last `measure`'s closing is committed
  /// (+∞ when no pair is watched): bigger than a margin exactly when every watched pair's
  /// `lower(p) − closing` of its clock is.
  [[nodiscard]] double least_after_closing();
  /// The watched pairs whose bound is not above `margin` (m), by clock and within one by
  /// increasing index; the view is valid until the next call. Allocation-free.
  [[nodiscard]] const std::vector<std::size_t>& pairs_within(double margin);
  /// Forgets every bound and the reference (the watched pairs stay).
  void clear();
  [[nodiscard]] const ArmState& reference() const { return at_; }
  [[nodiscard]] bool has_reference() const { return has_reference_; }
  [[nodiscard]] std::size_t size() const { return static_cast<std::size_t>(zero_.size()); }

 private:
  [[nodiscard]] Eigen::Index clock_index(std::size_t p) const {
    return static_cast<Eigen::Index>(pairs_->clock_of(p));
  }
  // The least z_p of clock c's watched pairs, brought up to date first if a pair of it changed.
  double least_zero(std::size_t c);

  const CollisionPairs* pairs_ = nullptr;
  Eigen::VectorXd clock_;    // t_c per clock (m)
  Eigen::VectorXd closing_;  // per clock, of the last measure (m)
  Eigen::VectorXd zero_;     // z_p per pair (m; −∞ when unknown)
  Eigen::VectorXd least_;    // per clock, the least z_p of its watched pairs (+∞ when none)
  std::vector<std::uint8_t> watched_;  // per pair
  std::vector<std::uint8_t> stale_;    // per clock: `least_` needs computing again
  std::vector<std::size_t> within_;    // the answer of `pairs_within`
  ArmState at_;
  bool has_reference_ = false;
};

}  // namespace telos::models
