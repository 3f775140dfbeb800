#pragma once

#include <string_view>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/models/robot/mico_link_shapes.hpp"
#include "telos/models/robot/resolved_rate_controller.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::models {

/// One body of a collision model as something to draw: its shape and where it is. Cylinders and
/// capsules lie along their local z, centred on the pose (as in the collision model).
struct ShapePose {
  BodyRef body;           ///< which body of the model
  std::string_view name;  ///< the model's name for it (valid while the model lives)
  ShapeKind kind = ShapeKind::kBox;
  double radius = 0.0;           ///< cylinder / capsule radius (m)
  double length = 0.0;           ///< cylinder height / capsule segment length (m)
  Vec3 box_size = Vec3::Zero();  ///< box full extents (m)
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape frame in the base frame
};

/// The fixed bodies of `model`'s scene as the collision model holds them: the table (if any)
/// first, then every object in scene order.
[[nodiscard]] std::vector<ShapePose> scene_shapes(const CollisionModel& model);

/// The arm's bodies at `state`, in `MicoLinkShapes` order, posed by the same shape model and
/// kinematics the collision world uses, so what is drawn is what collides.
/// @pre `state` is finite.
[[nodiscard]] std::vector<ShapePose> arm_shapes(const CollisionModel& model, const ArmState& state);

}  // namespace telos::models
