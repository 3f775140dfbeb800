#include "telos/models/operator/straight_line_reference.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

StraightLineReference::StraightLineReference(const Pose& start, const Pose& final)
    : start_(start), final_(final) {
  TELOS_CHECK(std::abs(start.orientation.norm() - 1.0) < 1e-6 &&
                  std::abs(final.orientation.norm() - 1.0) < 1e-6,
              "straight-line reference needs unit quaternions");
  const Vec3 d = final.position - start.position;
  length_m_ = d.norm();
  if (length_m_ > 1e-12) {
    direction_ = d / length_m_;
  } else {
    length_m_ = 0.0;
  }
}

Pose StraightLineReference::pose_at(double s_m) const {
  if (length_m_ <= 0.0) return final_;
  const double s = std::clamp(s_m, 0.0, length_m_);
  const double f = s / length_m_;
  Pose p;
  p.position = start_.position + s * direction_;
  p.orientation = start_.orientation.slerp(f, final_.orientation).normalized();
  return p;
}

ReferenceTarget StraightLineReference::look_ahead(const Vec3& ee_position, double progress_hint_m,
                                                  double look_ahead_m) const {
  ReferenceTarget out;
  if (length_m_ <= 0.0) {
    out.pose = final_;
    out.at_end = true;
    return out;
  }
  const double projected =
      std::clamp((ee_position - start_.position).dot(direction_), 0.0, length_m_);
  out.progress_m = std::max(std::clamp(progress_hint_m, 0.0, length_m_), projected);
  const double target_s = std::min(length_m_, out.progress_m + std::max(0.0, look_ahead_m));
  out.at_end = target_s >= length_m_;
  out.pose = out.at_end ? final_ : pose_at(target_s);
  return out;
}

ReplanResult StraightLineProvider::plan(const ReplanRequest& request) const {
  ReplanResult out;
  out.status = ReplanStatus::kOk;
  out.reference = std::make_shared<StraightLineReference>(request.ee_pose, request.goal_pose);
  return out;
}

}  // namespace telos::models
