// FCL's narrowphase behind `CollisionNarrowphase`: the collision module (telos_collision_fcl.so)
// and the only file that includes FCL.
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <variant>

#include "telos/models/world/collision_narrowphase.hpp"

namespace telos::models {
namespace {

// The FCL shape of a body, built on the stack per query: a few fields, no allocation, and no
// state that one query could leave for the next.
using Shape = std::variant<fcl::Boxd, fcl::Cylinderd, fcl::Capsuled>;

Shape make_shape(const ConvexBody& b) {
  switch (b.kind) {
    case ShapeKind::kBox:
      return fcl::Boxd(2.0 * b.half.x(), 2.0 * b.half.y(), 2.0 * b.half.z());
    case ShapeKind::kCylinder:
      return fcl::Cylinderd(b.radius, 2.0 * b.half_length);
    case ShapeKind::kCapsule:
      break;
  }
  return fcl::Capsuled(b.radius, 2.0 * b.half_length);
}

const fcl::CollisionGeometryd* geometry(const Shape& s) {
  return std::visit([](const auto& shape) -> const fcl::CollisionGeometryd* { return &shape; }, s);
}

class FclNarrowphase final : public CollisionNarrowphase {
 public:
  [[nodiscard]] bool collide(const ConvexBody& a, const ConvexBody& b) const override {
    const Shape sa = make_shape(a);
    const Shape sb = make_shape(b);
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: no per-call allocation
    fcl::CollisionResultd result;
    fcl::collide(geometry(sa), a.pose, geometry(sb), b.pose, request, result);
    return result.isCollision();
  }

  [[nodiscard]] NarrowphaseDistance distance(const ConvexBody& a,
                                             const ConvexBody& b) const override {
    const Shape sa = make_shape(a);
    const Shape sb = make_shape(b);
    const fcl::DistanceRequestd request(true, true);
    fcl::DistanceResultd result;  // fresh per pair: a reused result can report a stale distance
    fcl::distance(geometry(sa), a.pose, geometry(sb), b.pose, request, result);
    return {result.min_distance, result.nearest_points[0], result.nearest_points[1]};
  }

  [[nodiscard]] NarrowphaseDistance separation_hint(const ConvexBody& a,
                                                    const ConvexBody& b) const override {
    const Shape sa = make_shape(a);
    const Shape sb = make_shape(b);
    fcl::DistanceRequestd request(true);
    request.gjk_solver_type = fcl::GST_INDEP;  // FCL's own GJK: no per-call allocation
    fcl::DistanceResultd result;
    fcl::distance(geometry(sa), a.pose, geometry(sb), b.pose, request, result);
    return {result.min_distance, result.nearest_points[0], result.nearest_points[1]};
  }
};

}  // namespace
}  // namespace telos::models

/// The collision module's entry point (`kCollisionModuleEntryPoint`), the module's one exported
/// symbol.
extern "C" __attribute__((visibility("default"))) const telos::models::CollisionNarrowphase*
telos_collision_narrowphase_v1() {
  static const telos::models::FclNarrowphase narrowphase;
  return &narrowphase;
}
