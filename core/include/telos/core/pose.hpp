#pragma once

#include "telos/core/eigen.hpp"

namespace telos {

/// A rigid pose in the base frame: position (m) and orientation (unit quaternion).
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  /// The rotation matrix of `orientation`.
  [[nodiscard]] Mat3 rotation() const { return orientation.toRotationMatrix(); }
};

}  // namespace telos
