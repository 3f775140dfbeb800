#include "telos/models/robot/mico_link_shapes.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::models {

namespace {

using K = MicoKinematics;

// Base and shoulder: two cylinders of Kinova's base mesh radius, split at the first actuator.
constexpr double kBaseRadius = 0.0413;
constexpr double kBaseHeight = 0.15;
constexpr double kUpperArmRadius = 0.047;
constexpr double kForearmRadius = 0.045;
constexpr double kWristRadius = 0.039;
// The hand box spans kHandLength from joint 6 toward the fingers.
constexpr double kHandX = 0.063;
constexpr double kHandY = 0.109;
constexpr double kHandLength = 0.120;
constexpr double kProximalRadius = 0.017;
constexpr double kDistalRadius = 0.015;
constexpr double kProximalLength = 0.035;
constexpr double kDistalLength = 0.025;
constexpr double kFingerBaseY = 0.040;  // finger knuckle offset from the hand axis (m)
constexpr double kFingerOpen = -0.20;   // proximal inward tilt when open (rad)
constexpr double kFingerClosed = 0.30;  // proximal inward tilt when closed (rad)
constexpr double kDistalBend = 0.44;    // distal phalanx bends further in (rad)

// The shortest rotation that turns +z into the unit vector d: the quaternion half-way between
// them, (1 + z·d, z × d) normalised; for d = -z (no unique half-way), a half turn about x.
// Written out because Eigen's Quaternion::FromTwoVectors instantiates JacobiSVD for the
// antiparallel case, which costs seconds of compile time for a case a capsule never needs.
Quat rotation_from_z(const Vec3& d) {
  const double w = 1.0 + d.z();
  if (w < 1e-12) return Quat(0.0, 1.0, 0.0, 0.0);
  return Quat(w, -d.y(), d.x(), 0.0).normalized();
}

// The pose of a segment a→b's centre with local z along it.
Eigen::Isometry3d segment_pose(const Vec3& a, const Vec3& b) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_from_z((b - a).normalized()).toRotationMatrix();
  t.translation() = 0.5 * (a + b);
  return t;
}

LinkShape capsule(std::string_view name, double radius, double length, int parent) {
  return {name, ShapeKind::kCapsule, radius, length, Vec3::Zero(), parent};
}

}  // namespace

MicoLinkShapes::MicoLinkShapes() {
  const double k = K::kWristK;
  const double sa = std::sin(std::numbers::pi / 3.0);
  const double ca = std::cos(std::numbers::pi / 3.0);

  shapes_[kBase] = {"base", ShapeKind::kCylinder, kBaseRadius, kBaseHeight, Vec3::Zero(), -1};
  frame_[kBase] = 0;
  local_[kBase] = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, kBaseHeight / 2.0));

  shapes_[kShoulder] = {"shoulder",           ShapeKind::kCylinder, kBaseRadius,
                        K::kD1 - kBaseHeight, Vec3::Zero(),         kBase};
  frame_[kShoulder] = 0;  // symmetric about joint 1's axis: its pose never changes
  local_[kShoulder] =
      Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, 0.5 * (kBaseHeight + K::kD1)));

  // Upper arm: frame 1's origin to frame 2's, along x2 (a2 = D2).
  shapes_[kUpperArm] = capsule("upper_arm", kUpperArmRadius, K::kD2, kShoulder);
  frame_[kUpperArm] = 2;
  local_[kUpperArm] = segment_pose(Vec3(-K::kD2, 0.0, 0.0), Vec3::Zero());

  // Forearm: frame 3's origin to actuator 4, D3 along -z3.
  shapes_[kForearm] = capsule("forearm", kForearmRadius, K::kD3, kUpperArm);
  frame_[kForearm] = 3;
  local_[kForearm] = segment_pose(Vec3::Zero(), Vec3(0.0, 0.0, -K::kD3));

  // Wrist links: actuator 4 to 5 and 5 to 6. Each actuator sits k·D from the DH origin where the
  // two joint axes meet, on its own axis (z_{i-1} expressed in frame i is (0, sin α, cos α)).
  shapes_[kWrist1] = capsule("wrist_1", kWristRadius, K::kD4, kForearm);
  frame_[kWrist1] = 4;
  local_[kWrist1] = segment_pose(k * K::kD4 * Vec3(0.0, sa, ca), Vec3(0.0, 0.0, -k * K::kD4));

  shapes_[kWrist2] = capsule("wrist_2", kWristRadius, K::kD5, kWrist1);
  frame_[kWrist2] = 5;
  local_[kWrist2] = segment_pose(k * K::kD5 * Vec3(0.0, sa, ca), Vec3(0.0, 0.0, -k * K::kD5));

  // Hand: from actuator 6 (D6 behind the end effector on -z6) toward the fingers.
  shapes_[kHand] = {"hand", ShapeKind::kBox, 0.0, 0.0, Vec3(kHandX, kHandY, kHandLength), kWrist2};
  frame_[kHand] = 6;
  local_[kHand] = Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, -K::kD6 + kHandLength / 2.0));

  shapes_[kFinger1Proximal] = capsule("finger_1_proximal", kProximalRadius, kProximalLength, kHand);
  shapes_[kFinger1Distal] =
      capsule("finger_1_distal", kDistalRadius, kDistalLength, kFinger1Proximal);
  shapes_[kFinger2Proximal] = capsule("finger_2_proximal", kProximalRadius, kProximalLength, kHand);
  shapes_[kFinger2Distal] =
      capsule("finger_2_distal", kDistalRadius, kDistalLength, kFinger2Proximal);
  for (int i = kFinger1Proximal; i <= kFinger2Distal; ++i) {
    frame_[static_cast<std::size_t>(i)] = 6;
    local_[static_cast<std::size_t>(i)].setIdentity();  // set per closure in poses()
  }

  // Tree distance by walking up to the common ancestor.
  auto depth_path = [this](int body) {
    std::array<int, kArmBodyCount> path{};
    int n = 0;
    for (int b = body; b >= 0; b = shapes_[static_cast<std::size_t>(b)].parent) path[n++] = b;
    return std::pair{path, n};
  };
  for (int a = 0; a < kArmBodyCount; ++a) {
    for (int b = 0; b < kArmBodyCount; ++b) {
      const auto [pa, na] = depth_path(a);
      const auto [pb, nb] = depth_path(b);
      int distance = kArmBodyCount * 2;
      for (int i = 0; i < na; ++i) {
        for (int j = 0; j < nb; ++j) {
          if (pa[static_cast<std::size_t>(i)] == pb[static_cast<std::size_t>(j)]) {
            distance = std::min(distance, i + j);
          }
        }
      }
      const bool both_fingers = a >= kFinger1Proximal && b >= kFinger1Proximal;
      adjacent_[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] =
          distance <= 2 || both_fingers;
    }
  }
}

void MicoLinkShapes::poses(const LinkFrames& frames, double gripper, ArmBodyPoses* out) const {
  for (int i = 0; i < kArmBodyCount; ++i)
    (*out)[static_cast<std::size_t>(i)] = pose(frames, gripper, i);
}

Eigen::Isometry3d MicoLinkShapes::pose(const LinkFrames& frames, double gripper, int body) const {
  TELOS_CHECK(body >= 0 && body < kArmBodyCount, "body out of range");
  const auto ui = static_cast<std::size_t>(body);
  Eigen::Isometry3d out;  // frame * local, by MicoKinematics::compose (Eigen's product's bits)
  if (body < kFinger1Proximal) {
    MicoKinematics::compose(frames[static_cast<std::size_t>(frame_[ui])], local_[ui], &out);
    return out;
  }
  const double c = std::clamp(gripper, 0.0, 1.0);
  const double tilt = kFingerOpen + c * (kFingerClosed - kFingerOpen);
  const Eigen::Isometry3d& hand_frame = frames[6];
  // Finger 1 on +y6, finger 2 on -y6; both close toward the hand axis.
  const int finger = (body - kFinger1Proximal) / 2;
  const bool distal = (body - kFinger1Proximal) % 2 == 1;
  const double side = finger == 0 ? 1.0 : -1.0;
  const Vec3 knuckle(0.0, side * kFingerBaseY, -K::kD6 + kHandLength);
  // Rx(side * angle) turns z to (0, -side sin angle, cos angle): inward for both fingers.
  const Mat3 r1 = Eigen::AngleAxisd(side * tilt, Vec3::UnitX()).toRotationMatrix();
  Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
  if (!distal) {
    local.linear() = r1;
    local.translation() = knuckle + 0.5 * kProximalLength * r1.col(2);
    MicoKinematics::compose(hand_frame, local, &out);
    return out;
  }
  const Mat3 r2 = Eigen::AngleAxisd(side * (tilt + kDistalBend), Vec3::UnitX()).toRotationMatrix();
  const Vec3 joint = knuckle + kProximalLength * r1.col(2);
  local.linear() = r2;
  local.translation() = joint + 0.5 * kDistalLength * r2.col(2);
  MicoKinematics::compose(hand_frame, local, &out);
  return out;
}

bool MicoLinkShapes::adjacent(int a, int b) const {
  TELOS_CHECK(a >= 0 && a < kArmBodyCount && b >= 0 && b < kArmBodyCount, "body out of range");
  return adjacent_[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
}

Joints MicoLinkShapes::sweep_radius() {
  // Farthest arm point from each joint's axis, rounded up: j1/j2 the full reach plus the hand's
  // half-width, j3 elbow to fingertips, j4 and j5 the wrist to fingertips, j6 the hand's
  // half-diagonal and open fingers.
  return (Joints() << 0.85, 0.85, 0.65, 0.45, 0.35, 0.12).finished();
}

namespace {

// The farthest point of a body's shape from the origin of the frame that carries it, with the
// shape at `local` in that frame: a capsule or cylinder's axis end plus its radius, a box's
// farthest corner.
double reach_in_frame(const LinkShape& s, const Eigen::Isometry3d& local) {
  if (s.kind == ShapeKind::kBox) {
    double far = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 c(((corner & 1) ? 0.5 : -0.5) * s.box_size.x(),
                   ((corner & 2) ? 0.5 : -0.5) * s.box_size.y(),
                   ((corner & 4) ? 0.5 : -0.5) * s.box_size.z());
      far = std::max(far, (local * c).norm());
    }
    return far;
  }
  const Vec3 half = 0.5 * s.length * local.linear().col(2);
  return std::max((local.translation() + half).norm(), (local.translation() - half).norm()) +
         s.radius;
}

}  // namespace

BodyMotionRadii MicoLinkShapes::motion_radii() const {
  const MicoKinematics kinematics;
  const auto& dh = kinematics.dh();
  // Joint j turns about z_{j-1} through the origin o_{j-1} of frame j-1. A point p carried by
  // frame f >= j lies |a_j| off that axis at o_j plus at most |o_k − o_{k−1}| = sqrt(a_k² + d_k²)
  // per further link and its own distance from o_f: dist(p, axis_j) <= |a_j| + Σ_{k=j+1..f}
  // |o_k − o_{k−1}| + |p − o_f|, whatever the configuration (triangle inequality).
  std::array<double, 7> link{};  // |o_k − o_{k−1}|, k = 1..6
  for (std::size_t k = 1; k <= 6; ++k) link[k] = std::hypot(dh[k - 1].a, dh[k - 1].d);
  // Fingers: every point lies within knuckle + both phalanges + the thicker radius of the hand
  // frame's origin, and turns about its knuckle's x axis by at most the tilt range over the
  // closure range, at most that same length from the knuckle.
  const double finger_length = kProximalLength + kDistalLength + kProximalRadius;
  const double knuckle = Vec3(0.0, kFingerBaseY, -K::kD6 + kHandLength).norm();
  BodyMotionRadii out;
  for (int i = 0; i < kArmBodyCount; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const bool finger = i >= kFinger1Proximal;
    const double reach = finger ? knuckle + finger_length : reach_in_frame(shapes_[ui], local_[ui]);
    const int f = frame_[ui];
    out.frame[ui] = f;
    out.gripper[ui] = finger ? finger_length * (kFingerClosed - kFingerOpen) : 0.0;
    out.joint[ui].setZero();
    for (int j = 1; j <= f; ++j) {
      double r = std::abs(dh[static_cast<std::size_t>(j - 1)].a) + reach;
      for (int k = j + 1; k <= f; ++k) r += link[static_cast<std::size_t>(k)];
      out.joint[ui][j - 1] = r;
    }
  }
  return out;
}

}  // namespace telos::models
