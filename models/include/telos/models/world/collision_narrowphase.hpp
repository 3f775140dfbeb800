#pragma once

#include "telos/core/eigen.hpp"
#include "telos/models/world/collision_bounds.hpp"

namespace telos::models {

/// The exact distance of two bodies as the narrowphase computes it.
struct NarrowphaseDistance {
  /// Distance (m); negative when the bodies overlap (a penetration depth, or −1 where the solver
  /// computes none).
  double distance = 0.0;
  Vec3 point_a = Vec3::Zero();  ///< nearest point on the first body (base frame, m)
  Vec3 point_b = Vec3::Zero();  ///< nearest point on the second body
};

/// The exact tests of one pair of convex bodies (FCL's narrowphase), each a function of its two
/// arguments alone: the same bodies at the same poses, in the same argument order, give the same
/// answer whatever was asked before (there is no broadphase, no cached guess, and the request is
/// fixed: FCL's own GJK, `GST_INDEP`, with its default tolerances of 1e−6 m). Callers pass the
/// arm body first. Immutable and thread-safe; allocation-free for bodies that do not touch.
///
/// Everything here is header-only and pure virtual, so that the object implementing it can live
/// in a module loaded on first use (`CollisionModule`) that links no telos code.
class CollisionNarrowphase {
 public:
  virtual ~CollisionNarrowphase() = default;
  /// Whether `a` and `b` touch or overlap (FCL's collision test).
  [[nodiscard]] virtual bool collide(const ConvexBody& a, const ConvexBody& b) const = 0;
  /// Their distance and nearest points (FCL's distance query, signed, with nearest points).
  [[nodiscard]] virtual NarrowphaseDistance distance(const ConvexBody& a,
                                                     const ConvexBody& b) const = 0;
  /// Their distance without nearest points (cheaper), but the direction `point_b − point_a`
  /// between the points the solver stopped at, which may be off by centimetres in length (box
  /// against box) but points the right way: a hint for `separation_lower_bound`.
  [[nodiscard]] virtual NarrowphaseDistance separation_hint(const ConvexBody& a,
                                                            const ConvexBody& b) const = 0;
};

/// The entry point a collision module exports (C linkage): its narrowphase, alive for the
/// process. `_v1` names this interface's layout (and `ConvexBody`'s); a changed interface gets a
/// new name, so a module of another build fails to load with a clear message.
inline constexpr const char* kCollisionModuleEntryPoint = "telos_collision_narrowphase_v1";
using CollisionModuleEntryPoint = const CollisionNarrowphase* (*)();

}  // namespace telos::models
