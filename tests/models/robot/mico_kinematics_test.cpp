#include "telos/models/robot/mico_kinematics.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "models/robot/arm_test_support.hpp"

namespace telos::models {
namespace {

using std::numbers::pi;

TEST(MicoKinematics, KinovaHomePoseMatchesSpecToOneMillimetre) {
  // docs/robot.md check value: home q = (4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233) puts the
  // end effector at (0.2149, -0.2036, 0.4187) m.
  const MicoKinematics k;
  const Joints q = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();
  const Vec3 p = k.end_effector(q).translation();
  EXPECT_NEAR(p.x(), 0.2149, 1e-3);
  EXPECT_NEAR(p.y(), -0.2036, 1e-3);
  EXPECT_NEAR(p.z(), 0.4187, 1e-3);
}

TEST(MicoKinematics, StraightUpMatchesSpecToOneMillimetre) {
  // q = (0, π, π, 0, 0, 0): θ = (0, π/2, 3π/2, 0, −π, π/2). Upper arm and forearm point straight
  // up; the wrist's two 60° links zig-zag. By hand:
  //   y = (k D4 + k D5) sin 60° − e2 = 0.085570 · 0.866025 − 0.0070 = 0.0671
  //   z = D1 + D2 + (D3 + k D4) + (k D4 + k D5) cos 60° + (k D5 + D6)
  //     = 0.2755 + 0.29 + 0.166082 + 0.042785 + 0.202782 = 0.9771
  const MicoKinematics k;
  const Joints q = (Joints() << 0.0, pi, pi, 0.0, 0.0, 0.0).finished();
  const Vec3 p = k.end_effector(q).translation();
  EXPECT_NEAR(p.x(), 0.0, 1e-3);
  EXPECT_NEAR(p.y(), 0.0671, 1e-3);
  EXPECT_NEAR(p.z(), 0.9771, 1e-3);
}

TEST(MicoKinematics, LinkFramesEndAtTheEndEffectorAndStartAtTheShoulder) {
  const MicoKinematics k;
  const Joints q = (Joints() << 0.3, 2.0, 1.5, 0.4, 2.5, 1.0).finished();
  const LinkFrames f = k.link_frames(q);
  EXPECT_TRUE(f[0].isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(f[6].isApprox(k.end_effector(q), 1e-12));
  // Frame 1's origin sits at height D1 on joint 1's axis whatever q1 is.
  EXPECT_TRUE(f[1].translation().isApprox(MicoKinematics::shoulder(), 1e-12));
  const Pose pose = k.end_effector_pose(q);
  EXPECT_TRUE(pose.position.isApprox(f[6].translation(), 1e-12));
  EXPECT_TRUE(pose.rotation().isApprox(f[6].linear(), 1e-9));
}

RC_GTEST_PROP(MicoKinematics, EndEffectorFrameIsAProperRotation, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const Joints q = telos::testing::random_configuration(rng);
  const Mat3 r = MicoKinematics().end_effector(q).linear();
  RC_ASSERT((r.transpose() * r - Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-12);
  RC_ASSERT(std::abs(r.determinant() - 1.0) < 1e-12);
}

RC_GTEST_PROP(MicoKinematics, JacobianIsTheFiniteDifferenceOfForwardKinematics,
              (std::uint64_t seed)) {
  RandomStream rng(seed);
  const MicoKinematics k;
  const Joints q = telos::testing::random_configuration(rng);
  const Jacobian j = k.jacobian(q);
  const double h = 1e-6;
  for (int i = 0; i < 6; ++i) {
    Joints qp = q;
    Joints qm = q;
    qp[i] += h;
    qm[i] -= h;
    const Eigen::Isometry3d tp = k.end_effector(qp);
    const Eigen::Isometry3d tm = k.end_effector(qm);
    const Vec3 v = (tp.translation() - tm.translation()) / (2.0 * h);
    // Angular velocity: the rotation vector of R(q+h) R(q−h)ᵀ over 2h.
    const Eigen::AngleAxisd aa(Mat3(tp.linear() * tm.linear().transpose()));
    const Vec3 w = aa.angle() * aa.axis() / (2.0 * h);
    RC_ASSERT((j.block<3, 1>(0, i) - v).norm() < 1e-6);
    RC_ASSERT((j.block<3, 1>(3, i) - w).norm() < 1e-6);
  }
}

RC_GTEST_PROP(MicoKinematics, EndEffectorNeverFartherThan75CentimetresFromTheShoulder,
              (std::uint64_t seed)) {
  // Any angles at all, even outside the j2/j3 limits: reach is a property of link lengths.
  RandomStream rng(seed);
  Joints q;
  for (int i = 0; i < 6; ++i) q[i] = rng.uniform(-10.0, 10.0);
  const Vec3 p = MicoKinematics().end_effector(q).translation();
  RC_ASSERT((p - MicoKinematics::shoulder()).norm() <= 0.75);
}

// The forward kinematics composes its frames with `compose`: Eigen's isometry product, bit for
// bit, on random poses, on link frames of random configurations, and on axis-aligned rotations
// (exact zeros and ones, both signs of zero), in place too.
RC_GTEST_PROP(MicoKinematics, ComposeIsEigensProductBitForBit, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const auto random_pose = [&] {
    const int kind = static_cast<int>(rng.below(3));
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (kind == 0) {
      Quat q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
      t.linear() = q.normalized().toRotationMatrix();
    } else if (kind == 1) {
      const auto frames = MicoKinematics().link_frames(telos::testing::random_configuration(rng));
      return frames[rng.below(frames.size())];
    } else {
      const double quarter = std::numbers::pi / 2.0 * static_cast<double>(rng.below(4));
      t.linear() = Eigen::AngleAxisd(quarter, Vec3::Unit(static_cast<Eigen::Index>(rng.below(3))))
                       .toRotationMatrix();
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          if (t(r, c) == 0.0 && rng.bernoulli(0.5)) t(r, c) = -0.0;
        }
      }
    }
    for (int i = 0; i < 3; ++i) t.translation()[i] = rng.bernoulli(0.2) ? 0.0 : rng.normal();
    return t;
  };
  const Eigen::Isometry3d a = random_pose();
  const Eigen::Isometry3d b = random_pose();
  const Eigen::Isometry3d expected = a * b;
  Eigen::Isometry3d out;
  MicoKinematics::compose(a, b, &out);
  RC_ASSERT(std::memcmp(out.matrix().data(), expected.matrix().data(), sizeof(double) * 16) == 0);
  Eigen::Isometry3d in_place = a;
  MicoKinematics::compose(in_place, b, &in_place);
  RC_ASSERT(std::memcmp(in_place.matrix().data(), expected.matrix().data(), sizeof(double) * 16) ==
            0);
}

}  // namespace
}  // namespace telos::models
