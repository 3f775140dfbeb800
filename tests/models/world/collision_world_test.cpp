#include "telos/models/world/collision_world.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <thread>
#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "models/world/scene_test_support.hpp"

namespace telos::models {
namespace {

using telos::testing::make_box;

const Joints kHome = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();
// Shoulder and j2/j3 bent so the hand points down through the table top (end effector at
// z ≈ −0.29 m).
const Joints kIntoTable = (Joints() << 0.0, 1.0, 4.0, 0.0, 0.0, 0.0).finished();
// Curled up: the hand comes back onto the shoulder (end effector at (−0.01, 0.04, 0.30) m).
const Joints kHandOnShoulder = (Joints() << 0.0, 4.96, 0.97, 4.48, 3.79, 3.96).finished();

Scene table_only() { return Scene(Scene::default_table(), {}, {}, "table only"); }

std::string pair_text(const BodyPair& p) {
  return std::string(p.name_a) + "-" + std::string(p.name_b);
}

TEST(CollisionWorld, HomePoseIsFreeWithTheClosestPairNamed) {
  CollisionWorld w(telos::testing::tabletop_scene(4));
  EXPECT_FALSE(w.collide(ArmState{kHome, 0.0}).in_collision);
  const DistanceResult d = w.distance();
  EXPECT_FALSE(d.in_collision);
  EXPECT_GT(d.distance, 0.01);
  EXPECT_FALSE(d.pair.name_a.empty());
  EXPECT_FALSE(d.pair.name_b.empty());
  // The nearest points are the distance apart.
  EXPECT_NEAR((d.point_a - d.point_b).norm(), d.distance, 1e-6);
}

TEST(CollisionWorld, ArmThroughTheTableCollidesWithTheTable) {
  CollisionWorld w(table_only());
  CollisionRequest scene_only;
  scene_only.self = false;
  const CollisionResult c = w.collide(ArmState{kIntoTable, 0.0}, scene_only);
  ASSERT_TRUE(c.in_collision);
  EXPECT_EQ(c.pair.b.kind, BodyRef::Kind::kTable);
  EXPECT_EQ(c.pair.name_b, "table");
  EXPECT_LT(w.distance(scene_only).distance, 0.0);
}

TEST(CollisionWorld, BoxAroundTheHandCollidesUnlessIgnored) {
  const Vec3 hand =
      MicoKinematics().end_effector(kHome) * Vec3(0.0, 0.0, -0.10);  // the hand box's centre
  const Scene s(Scene::default_table(),
                {make_box("far", Vec3(0.1, 0.1, 0.1), Vec3(0.0, 0.6, 0.05)),
                 make_box("cage", Vec3(0.05, 0.05, 0.05), hand)},
                {}, "cage");
  CollisionWorld w(s);
  const CollisionResult c = w.collide(ArmState{kHome, 0.0});
  ASSERT_TRUE(c.in_collision);
  EXPECT_EQ(c.pair.name_b, "cage");
  EXPECT_EQ(c.pair.b, (BodyRef{BodyRef::Kind::kObject, 1}));
  CollisionRequest ignore;
  ignore.ignore_object = 1;
  EXPECT_FALSE(w.collide(ignore).in_collision);
  EXPECT_GT(w.distance(ignore).distance, 0.0);
}

TEST(CollisionWorld, HandOnShoulderIsASelfCollision) {
  CollisionWorld w(table_only());
  const CollisionResult c = w.collide(ArmState{kHandOnShoulder, 0.0});
  ASSERT_TRUE(c.in_collision);
  // Curled up, the hand and a finger touch the shoulder and the upper arm; the pair reported is
  // the one farthest out the chain (CollisionResult): the outer finger's tip on the upper arm.
  EXPECT_EQ(pair_text(c.pair), "upper_arm-finger_2_distal");
  CollisionRequest scene_only;
  scene_only.self = false;
  EXPECT_FALSE(w.collide(scene_only).in_collision);
  CollisionRequest self_only;
  self_only.scene = false;
  const DistanceResult d = w.distance(self_only);
  EXPECT_TRUE(d.in_collision);
  EXPECT_LT(d.distance, 0.0);
}

RC_GTEST_PROP(CollisionWorld, DistanceIsNonNegativeExactlyWhenFree, (std::uint64_t seed)) {
  static CollisionWorld w(telos::testing::tabletop_scene(6));
  RandomStream rng(seed);
  const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
  const bool colliding = w.collide(s).in_collision;
  const DistanceResult d = w.distance();
  RC_ASSERT(d.in_collision == colliding);
  RC_ASSERT((d.distance >= 0.0) == !colliding);
  RC_ASSERT(!d.pair.name_a.empty());
}

RC_GTEST_PROP(CollisionWorld, SceneFarAwayRemovesEveryCollisionWithIt, (std::uint64_t seed)) {
  static CollisionWorld near(telos::testing::tabletop_scene(6));
  static CollisionWorld far(telos::testing::tabletop_scene(6).translated(Vec3(100, -100, 100)));
  RandomStream rng(seed);
  const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
  CollisionRequest scene_only;
  scene_only.self = false;
  CollisionRequest self_only;
  self_only.scene = false;
  RC_ASSERT(!far.collide(s, scene_only).in_collision);
  RC_ASSERT(far.distance(scene_only).distance > 90.0);
  // What is left is self-collision, the same as near the scene.
  RC_ASSERT(far.collide(s).in_collision == near.collide(s, self_only).in_collision);
}

RC_GTEST_PROP(CollisionWorld, AdjacentBodiesAreNeverReported, (std::uint64_t seed)) {
  static CollisionWorld w(table_only());
  RandomStream rng(seed);
  const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
  CollisionRequest self_only;
  self_only.scene = false;
  const CollisionResult c = w.collide(s, self_only);
  if (c.in_collision) RC_ASSERT(!w.model().arm().adjacent(c.pair.a.index, c.pair.b.index));
  const DistanceResult d = w.distance(self_only);
  RC_ASSERT(!w.model().arm().adjacent(d.pair.a.index, d.pair.b.index));
}

TEST(CollisionWorld, AdjacentBodiesOverlapButAreNotReported) {
  // At home the shoulder cylinder and the upper arm's capsule overlap at joint 2 (both are
  // built around it), yet home is collision-free.
  CollisionWorld w(table_only());
  CollisionRequest self_only;
  self_only.scene = false;
  EXPECT_FALSE(w.collide(ArmState{kHome, 0.0}, self_only).in_collision);
  EXPECT_TRUE(w.model().arm().adjacent(MicoLinkShapes::kShoulder, MicoLinkShapes::kUpperArm));
}

TEST(CollisionWorld, MotionThroughATwoCentimetreObjectIsCaught) {
  // Joint 1 swings the hand 0.6 rad (≈ 18 cm at 0.3 m from the axis) across a 2 cm cube placed
  // at the hand's centre halfway through: both ends are free, the middle is not.
  const MicoKinematics k;
  const Joints mid = kHome;
  Joints from = mid;
  Joints to = mid;
  from[0] -= 0.3;
  to[0] += 0.3;
  const Vec3 centre = k.end_effector(mid) * Vec3(0.0, 0.0, -0.10);
  CollisionWorld w(
      Scene(std::nullopt, {make_box("pebble", Vec3(0.02, 0.02, 0.02), centre)}, {}, "pebble"));
  ASSERT_FALSE(w.collide(ArmState{from, 0.0}).in_collision);
  ASSERT_FALSE(w.collide(ArmState{to, 0.0}).in_collision);
  const MotionCheckResult m = w.check_motion({from, 0.0}, {to, 0.0});
  EXPECT_TRUE(m.in_collision);
  EXPECT_GT(m.fraction, 0.0);
  EXPECT_LT(m.fraction, 1.0);
  EXPECT_EQ(m.pair.name_b, "pebble");
  EXPECT_GT(m.samples, 1);
  // Checking the end point alone (a resolution coarser than the whole sweep) misses it.
  MotionCheckOptions coarse;
  coarse.resolution_m = 10.0;
  EXPECT_FALSE(w.check_motion({from, 0.0}, {to, 0.0}, coarse).in_collision);
  const auto event = w.check_tick({from, 0.0}, {to, 0.0}, 17);
  ASSERT_TRUE(event.has_value());
  EXPECT_EQ(event->tick, 17);
  EXPECT_FALSE(w.check_tick({from, 0.0}, {from, 0.5}, 18).has_value());
}

TEST(CollisionWorld, CopiesShareGeometryAndAreIndependent) {
  CollisionWorld a(telos::testing::tabletop_scene(4));
  a.set_state({kIntoTable, 0.0});
  CollisionWorld b = a;
  EXPECT_EQ(&a.model(), &b.model());
  EXPECT_TRUE(b.state().q.isApprox(kIntoTable));
  EXPECT_TRUE(b.collide().in_collision);
  b.set_state({kHome, 0.0});
  EXPECT_FALSE(b.collide().in_collision);
  EXPECT_TRUE(a.collide().in_collision);
  CollisionWorld c(std::move(b));
  EXPECT_FALSE(c.collide().in_collision);
  c = a;
  EXPECT_TRUE(c.collide().in_collision);
}

TEST(CollisionWorld, CopiesOnManyThreadsAgreeWithOneThread) {
  const auto model = CollisionModel::make(telos::testing::tabletop_scene(6));
  constexpr int kThreads = 4;
  constexpr int kQueries = 300;
  const auto run = [&](CollisionWorld& w, std::vector<double>* out) {
    RandomStream rng(99);
    for (int i = 0; i < kQueries; ++i) {
      const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
      out->push_back(w.distance(s).distance);
    }
  };
  CollisionWorld serial_world(model);
  std::vector<double> serial;
  run(serial_world, &serial);
  std::vector<std::vector<double>> results(kThreads);
  std::vector<std::thread> threads;
  const CollisionWorld prototype(model);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      CollisionWorld mine = prototype;
      run(mine, &results[static_cast<std::size_t>(t)]);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : results) EXPECT_EQ(r, serial);
}

}  // namespace
}  // namespace telos::models
