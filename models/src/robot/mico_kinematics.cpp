#include "telos/models/robot/mico_kinematics.hpp"

#include <cmath>
#include <numbers>

namespace telos::models {

namespace {
constexpr double kPi = std::numbers::pi;

// Rz(θ) Tz(d) Tx(a) Rx(α), written out: the classic DH link transform, with cos α and sin α
// given (they are constant per row).
Eigen::Isometry3d dh_transform(const DhRow& row, double ca, double sa, double theta) {
  const double ct = std::cos(theta);
  const double st = std::sin(theta);
  Eigen::Isometry3d t;
  Eigen::Matrix4d& m = t.matrix();
  m << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,   //
      0.0, sa, ca, row.d,                  //
      0.0, 0.0, 0.0, 1.0;
  return t;
}
}  // namespace

MicoKinematics::MicoKinematics() {
  const double k = kWristK;
  dh_ = {{
      {0.0, kPi / 2.0, kD1, -1.0, 0.0},
      {kD2, kPi, 0.0, 1.0, -kPi / 2.0},
      {0.0, kPi / 2.0, -kE2, 1.0, kPi / 2.0},
      {0.0, kPi / 3.0, -(kD3 + k * kD4), 1.0, 0.0},
      {0.0, kPi / 3.0, -(k * kD4 + k * kD5), 1.0, -kPi},
      {0.0, kPi, -(k * kD5 + kD6), 1.0, kPi / 2.0},
  }};
  for (std::size_t i = 0; i < dh_.size(); ++i) {
    cos_alpha_[i] = std::cos(dh_[i].alpha);
    sin_alpha_[i] = std::sin(dh_[i].alpha);
  }
}

void MicoKinematics::link_frames(const Joints& q, LinkFrames* frames) const {
  LinkFrames& f = *frames;
  f[0].setIdentity();
  for (int i = 0; i < 6; ++i) {
    const DhRow& row = dh_[static_cast<std::size_t>(i)];
    const auto ui = static_cast<std::size_t>(i);
    f[ui + 1] =
        f[ui] * dh_transform(row, cos_alpha_[ui], sin_alpha_[ui], row.sign * q[i] + row.offset);
  }
}

LinkFrames MicoKinematics::link_frames(const Joints& q) const {
  LinkFrames f;
  link_frames(q, &f);
  return f;
}

Eigen::Isometry3d MicoKinematics::end_effector(const Joints& q) const {
  LinkFrames f;
  link_frames(q, &f);
  return f[6];
}

Pose MicoKinematics::end_effector_pose(const Joints& q) const {
  LinkFrames f;
  link_frames(q, &f);
  return end_effector_pose(f);
}

Pose MicoKinematics::end_effector_pose(const LinkFrames& frames) {
  const Eigen::Isometry3d& t = frames[6];
  Pose p;
  p.position = t.translation();
  p.orientation = Quat(t.linear()).normalized();
  return p;
}

Jacobian MicoKinematics::jacobian(const LinkFrames& frames) const {
  Jacobian j;
  const Vec3 p_ee = frames[6].translation();
  for (int i = 0; i < 6; ++i) {
    // Joint i turns about z of frame i-1 through its origin; dθ/dq = sign.
    const Eigen::Isometry3d& f = frames[static_cast<std::size_t>(i)];
    const Vec3 z = f.linear().col(2) * dh_[static_cast<std::size_t>(i)].sign;
    j.block<3, 1>(0, i) = z.cross(p_ee - f.translation());
    j.block<3, 1>(3, i) = z;
  }
  return j;
}

Jacobian MicoKinematics::jacobian(const Joints& q) const {
  LinkFrames f;
  link_frames(q, &f);
  return jacobian(f);
}

}  // namespace telos::models
