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
    compose(f[ui], dh_transform(row, cos_alpha_[ui], sin_alpha_[ui], row.sign * q[i] + row.offset),
            &f[ui + 1]);
  }
}

void MicoKinematics::compose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                             Eigen::Isometry3d* out) {
  // Column-major 4×4 storage: l[r + 4c] is a(r, c). Eigen sums rows 0 and 1 as packets,
  // (l0 r0 + l1 r1) + l2 r2, and the last row as a reduction, l0 r0 + (l1 r1 + l2 r2).
  const double* l = a.matrix().data();
  const double* r = b.matrix().data();
  Eigen::Matrix4d m;  // `out` may be `a` or `b`
  double* o = m.data();
  for (int c = 0; c < 4; ++c) {
    const double r0 = r[4 * c];
    const double r1 = r[4 * c + 1];
    const double r2 = r[4 * c + 2];
    o[4 * c] = (l[0] * r0 + l[4] * r1) + l[8] * r2;
    o[4 * c + 1] = (l[1] * r0 + l[5] * r1) + l[9] * r2;
    o[4 * c + 2] = l[2] * r0 + (l[6] * r1 + l[10] * r2);
    o[4 * c + 3] = 0.0;
  }
  o[12] += l[12];
  o[13] += l[13];
  o[14] += l[14];
  o[15] = 1.0;
  out->matrix() = m;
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
