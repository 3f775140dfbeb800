#include "telos/models/robot/mico_link_shapes.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "models/robot/arm_test_support.hpp"

namespace telos::models {
namespace {

TEST(MicoLinkShapes, RadiiAreTheFittedOnes) {
  const MicoLinkShapes s;
  const auto& b = s.shapes();
  EXPECT_EQ(b[MicoLinkShapes::kBase].radius, 0.0413);
  EXPECT_EQ(b[MicoLinkShapes::kShoulder].radius, 0.0413);
  EXPECT_EQ(b[MicoLinkShapes::kUpperArm].radius, 0.047);
  EXPECT_EQ(b[MicoLinkShapes::kUpperArm].length, 0.29);
  EXPECT_EQ(b[MicoLinkShapes::kForearm].radius, 0.045);
  EXPECT_EQ(b[MicoLinkShapes::kWrist1].radius, 0.039);
  EXPECT_EQ(b[MicoLinkShapes::kWrist2].radius, 0.039);
  EXPECT_TRUE(b[MicoLinkShapes::kHand].box_size.isApprox(Vec3(0.063, 0.109, 0.120)));
  EXPECT_EQ(b[MicoLinkShapes::kFinger1Proximal].radius, 0.017);
  EXPECT_EQ(b[MicoLinkShapes::kFinger2Distal].radius, 0.015);
}

TEST(MicoLinkShapes, UpperArmSpansShoulderToElbow) {
  // The upper arm's capsule is centred between DH origins 1 and 2, its axis along the link.
  const MicoKinematics k;
  const MicoLinkShapes s;
  const Joints q = (Joints() << 0.3, 2.0, 1.5, 0.4, 2.5, 1.0).finished();
  const LinkFrames f = k.link_frames(q);
  ArmBodyPoses p;
  s.poses(f, 0.0, &p);
  const Vec3 o1 = f[1].translation();
  const Vec3 o2 = f[2].translation();
  const Eigen::Isometry3d& u = p[MicoLinkShapes::kUpperArm];
  EXPECT_TRUE(u.translation().isApprox(0.5 * (o1 + o2), 1e-12));
  EXPECT_NEAR(std::abs(u.linear().col(2).dot((o2 - o1).normalized())), 1.0, 1e-12);
  // The hand box is centred 0.10 m behind the end effector on its approach axis.
  const Vec3 hand = p[MicoLinkShapes::kHand].translation();
  EXPECT_TRUE(hand.isApprox(f[6].translation() - 0.10 * f[6].linear().col(2), 1e-12));
}

TEST(MicoLinkShapes, ClosingTheGripperBringsTheFingertipsTogether) {
  const MicoKinematics k;
  const MicoLinkShapes s;
  const LinkFrames f = k.link_frames(Joints::Constant(2.0));
  ArmBodyPoses open;
  ArmBodyPoses closed;
  s.poses(f, 0.0, &open);
  s.poses(f, 1.0, &closed);
  const auto gap = [](const ArmBodyPoses& p) {
    return (p[MicoLinkShapes::kFinger1Distal].translation() -
            p[MicoLinkShapes::kFinger2Distal].translation())
        .norm();
  };
  EXPECT_LT(gap(closed), gap(open) - 0.03);
}

TEST(MicoLinkShapes, AdjacencyIsSymmetricAndCoversNeighbours) {
  const MicoLinkShapes s;
  for (int a = 0; a < kArmBodyCount; ++a) {
    EXPECT_TRUE(s.adjacent(a, a));
    for (int b = 0; b < kArmBodyCount; ++b) EXPECT_EQ(s.adjacent(a, b), s.adjacent(b, a));
  }
  EXPECT_TRUE(s.adjacent(MicoLinkShapes::kUpperArm, MicoLinkShapes::kForearm));
  EXPECT_TRUE(s.adjacent(MicoLinkShapes::kForearm, MicoLinkShapes::kWrist2));
  EXPECT_TRUE(s.adjacent(MicoLinkShapes::kFinger1Distal, MicoLinkShapes::kFinger2Distal));
  EXPECT_FALSE(s.adjacent(MicoLinkShapes::kUpperArm, MicoLinkShapes::kHand));
  EXPECT_FALSE(s.adjacent(MicoLinkShapes::kBase, MicoLinkShapes::kFinger1Distal));
}

RC_GTEST_PROP(MicoLinkShapes, SweepRadiusBoundsEveryBodysMotion, (std::uint64_t seed)) {
  // Moving one joint by a small angle moves no body's centre or segment end farther than the
  // sweep radius times the angle.
  RandomStream rng(seed);
  const MicoKinematics k;
  const MicoLinkShapes s;
  const Joints q = telos::testing::random_configuration(rng);
  const int joint = static_cast<int>(rng.below(6));
  const double dq = 1e-3;
  Joints q2 = q;
  q2[joint] += dq;
  ArmBodyPoses a;
  ArmBodyPoses b;
  const double gripper = rng.uniform();
  s.poses(k.link_frames(q), gripper, &a);
  s.poses(k.link_frames(q2), gripper, &b);
  const double bound = MicoLinkShapes::sweep_radius()[joint] * dq;
  for (int i = 0; i < kArmBodyCount; ++i) {
    const LinkShape& shape = s.shapes()[static_cast<std::size_t>(i)];
    const double half = shape.kind == ShapeKind::kBox ? 0.5 * shape.box_size.norm()
                                                      : 0.5 * shape.length + shape.radius;
    // Points of the body lie within `half` of its centre: check the centre and the far points
    // along each local axis.
    for (const Vec3& local : {Vec3(0, 0, 0), Vec3(half, 0, 0), Vec3(-half, 0, 0), Vec3(0, half, 0),
                              Vec3(0, -half, 0), Vec3(0, 0, half), Vec3(0, 0, -half)}) {
      const double moved =
          (a[static_cast<std::size_t>(i)] * local - b[static_cast<std::size_t>(i)] * local).norm();
      RC_ASSERT(moved <= bound * 1.0001);
    }
  }
}

}  // namespace
}  // namespace telos::models
