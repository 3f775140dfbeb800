#include "telos/models/world/scene_shapes.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/world/scene_test_support.hpp"

namespace telos::models {
namespace {

// Largest difference of two rigid transforms, entry by entry (rotation and translation, m).
double transform_gap(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
}

// Signed distance from `p` (base frame) to the surface of shape `s`, as drawn (0 on it).
double surface_gap(const ShapePose& s, const Vec3& p) {
  const Vec3 local = s.pose.inverse() * p;
  const double h = s.length / 2.0;
  switch (s.kind) {
    case ShapeKind::kBox:
      return (local.cwiseAbs() - s.box_size / 2.0).maxCoeff();
    case ShapeKind::kCylinder:
      return std::max(local.head<2>().norm() - s.radius, std::abs(local.z()) - h);
    case ShapeKind::kCapsule:
      break;
  }
  const double z = std::clamp(local.z(), -h, h);
  return (local - Vec3(0.0, 0.0, z)).norm() - s.radius;
}

const Joints kShapesHome =
    (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();

TEST(SceneShapes, SceneBodiesAreTheTableThenEveryObjectAsTheSceneHoldsThem) {
  const Scene scene = telos::testing::tabletop_scene(4);
  const CollisionModel model(scene);
  const auto shapes = scene_shapes(model);
  ASSERT_EQ(shapes.size(), 1 + scene.objects().size());
  EXPECT_EQ(shapes[0].body.kind, BodyRef::Kind::kTable);
  EXPECT_EQ(shapes[0].name, scene.table()->name);
  EXPECT_TRUE(shapes[0].box_size.isApprox(Vec3(1.2, 1.6, 0.05)));
  EXPECT_NEAR(shapes[0].pose.translation().x(), 0.35, 1e-12);
  for (std::size_t i = 0; i < scene.objects().size(); ++i) {
    const SceneObject& o = scene.objects()[i];
    const ShapePose& s = shapes[i + 1];
    EXPECT_EQ(s.body, (BodyRef{BodyRef::Kind::kObject, static_cast<int>(i)}));
    EXPECT_EQ(s.name, o.name);
    EXPECT_EQ(s.kind, o.kind);
    EXPECT_EQ(s.length, o.height);
    EXPECT_LT((s.pose.translation() - o.pose.position).norm(), 1e-15);
    EXPECT_EQ(model.name(s.body), s.name);
  }
}

TEST(SceneShapes, HandBoxSitsATenthOfAMetreBehindTheEndEffectorStraightUp) {
  // Straight up (docs/robot.md): the end effector is at (0, 0.0671, 0.9771) m; the hand box spans
  // 0.12 m from joint 6, which is D6 = 0.16 m behind the end effector, so its centre is
  // 0.16 − 0.06 = 0.10 m behind it along the hand axis.
  const CollisionModel model(Scene{});
  const Joints up = (Joints() << 0.0, std::numbers::pi, std::numbers::pi, 0.0, 0.0, 0.0).finished();
  const auto arm = arm_shapes(model, ArmState{up, 0.0});
  ASSERT_EQ(arm.size(), static_cast<std::size_t>(kArmBodyCount));
  const ShapePose& hand = arm[MicoLinkShapes::kHand];
  EXPECT_EQ(hand.name, "hand");
  EXPECT_EQ(hand.kind, ShapeKind::kBox);
  const Eigen::Isometry3d ee = model.kinematics().end_effector(up);
  EXPECT_NEAR(ee.translation().z(), 0.9771, 1e-4);
  EXPECT_NEAR((hand.pose.translation() - ee.translation()).norm(), 0.10, 1e-12);
  EXPECT_NEAR(hand.pose.translation().z(), 0.9771 - 0.10, 1e-4);
}

RC_GTEST_PROP(SceneShapes, ArmShapesAgreeWithTheCollisionWorldsPoses, ()) {
  const auto q = *rc::gen::container<std::vector<int>>(6, rc::gen::inRange(0, 62832));
  const int g = *rc::gen::inRange(0, 1001);
  ArmState state;
  for (int i = 0; i < 6; ++i) state.q[i] = q[static_cast<std::size_t>(i)] * 1e-4;
  state.gripper = g * 1e-3;
  CollisionWorld world(telos::testing::tabletop_scene(4));
  world.set_state(state);
  const auto arm = arm_shapes(world.model(), state);
  RC_ASSERT(arm.size() == static_cast<std::size_t>(kArmBodyCount));
  for (int i = 0; i < kArmBodyCount; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const LinkShape& link = world.model().arm().shapes()[ui];
    RC_ASSERT(arm[ui].name == link.name);
    RC_ASSERT(arm[ui].kind == link.kind);
    RC_ASSERT(arm[ui].radius == link.radius);
    RC_ASSERT(arm[ui].length == link.length);
    RC_ASSERT(transform_gap(arm[ui].pose, world.body_poses()[ui]) <= 1e-9);
  }
}

RC_GTEST_PROP(SceneShapes, TheNearestPointsFclReportsLieOnTheDrawnShapes, ()) {
  // An independent check through FCL itself: the nearest point the collision world reports on
  // an arm body lies on the surface of that body as exported for drawing (free configurations
  // within 0.4 rad of the home pose; nearest points are computed to FCL's tolerance).
  const auto dq = *rc::gen::container<std::vector<int>>(6, rc::gen::inRange(-4000, 4001));
  ArmState state;
  for (int i = 0; i < 6; ++i) state.q[i] = kShapesHome[i] + dq[static_cast<std::size_t>(i)] * 1e-4;
  CollisionWorld world(telos::testing::tabletop_scene(4));
  world.set_state(state);
  const DistanceResult d = world.distance();
  RC_PRE(!d.in_collision && d.pair.a.kind == BodyRef::Kind::kArm);
  const auto arm = arm_shapes(world.model(), state);
  RC_ASSERT(std::abs(surface_gap(arm[static_cast<std::size_t>(d.pair.a.index)], d.point_a)) <=
            1e-4);
  if (d.pair.b.kind == BodyRef::Kind::kArm) {
    RC_ASSERT(std::abs(surface_gap(arm[static_cast<std::size_t>(d.pair.b.index)], d.point_b)) <=
              1e-4);
  } else {
    const auto scene = scene_shapes(world.model());
    const std::size_t b =
        d.pair.b.kind == BodyRef::Kind::kTable ? 0 : 1 + static_cast<std::size_t>(d.pair.b.index);
    RC_ASSERT(std::abs(surface_gap(scene[b], d.point_b)) <= 1e-4);
  }
}

}  // namespace
}  // namespace telos::models
