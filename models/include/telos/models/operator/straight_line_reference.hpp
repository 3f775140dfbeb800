#pragma once

#include "telos/models/operator/operator_reference.hpp"

namespace telos::models {

/// A straight Cartesian segment from a start pose to a final pose: the position moves linearly
/// with arc length and the orientation follows the slerp at the same fraction. For tests and for
/// scenes without obstacles.
class StraightLineReference final : public OperatorReference {
 public:
  /// @pre both orientations are unit quaternions (checked: aborts otherwise).
  StraightLineReference(const Pose& start, const Pose& final);

  [[nodiscard]] double length_m() const override { return length_m_; }
  [[nodiscard]] Pose final_pose() const override { return final_; }
  [[nodiscard]] ReferenceTarget look_ahead(const Vec3& ee_position, double progress_hint_m,
                                           double look_ahead_m) const override;
  /// The pose at arc length `s_m`, clamped to [0, length_m()].
  [[nodiscard]] Pose pose_at(double s_m) const;

 private:
  Pose start_;
  Pose final_;
  Vec3 direction_ = Vec3::Zero();  // unit, or zero for a zero-length segment
  double length_m_ = 0.0;
};

/// Plans a `StraightLineReference` from the request's current end-effector pose to its goal pose.
/// Always succeeds.
class StraightLineProvider final : public ReferenceProvider {
 public:
  [[nodiscard]] ReplanResult plan(const ReplanRequest& request) const override;
};

}  // namespace telos::models
