#include "telos/models/world/collision_world.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <limits>
#include <thread>
#include <utility>
#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "models/world/scene_test_support.hpp"
#include "telos/models/robot/joint_limits.hpp"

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

// The report order, worked out from the rule of `CollisionResult::pair` for a table and two
// objects: the scene pairs first, the outermost arm body (finger 2's distal phalanx, index 10)
// against the table, then against object 0 and object 1, then finger 2's proximal phalanx (9);
// the self pairs last, the outermost outer body first and, for the same one, the outer inner
// body first.
TEST(CollisionModel, ReportOrderFollowsThePairRule) {
  const CollisionModel m(telos::testing::tabletop_scene(2));
  const auto& pairs = m.pairs().pairs();
  const auto& order = m.report_order();
  ASSERT_EQ(order.size(), pairs.size());
  const auto at = [&](std::size_t k) { return pairs[order[k]]; };
  const auto other = [&](std::size_t k) { return m.other(at(k)); };
  EXPECT_EQ(at(0).arm, MicoLinkShapes::kFinger2Distal);
  EXPECT_EQ(other(0).kind, BodyRef::Kind::kTable);
  EXPECT_EQ(other(1), (BodyRef{BodyRef::Kind::kObject, 0}));
  EXPECT_EQ(other(2), (BodyRef{BodyRef::Kind::kObject, 1}));
  EXPECT_EQ(at(3).arm, MicoLinkShapes::kFinger2Proximal);
  // 10 arm bodies against the table, 11 against each object: then the self pairs.
  const std::size_t scene = 10 + 2 * 11;
  for (std::size_t k = 0; k < scene; ++k) EXPECT_FALSE(at(k).self) << k;
  for (std::size_t k = scene; k < order.size(); ++k) {
    ASSERT_TRUE(at(k).self) << k;
    if (k + 1 < order.size()) {
      EXPECT_TRUE(at(k).other > at(k + 1).other ||
                  (at(k).other == at(k + 1).other && at(k).arm > at(k + 1).arm))
          << k;
    }
  }
  // Every pair once.
  std::vector<std::size_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t p = 0; p < sorted.size(); ++p) EXPECT_EQ(sorted[p], p);
}

// The margin that lets a pair be skipped: above 1 mm, a thousand times FCL's tolerance.
TEST(CollisionModel, PairsMoreThanAMillimetreApartAreProvablyApart) {
  EXPECT_FALSE(provably_apart(1e-3));
  EXPECT_TRUE(provably_apart(1.0001e-3));
  EXPECT_FALSE(provably_apart(-std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(provably_apart(std::numeric_limits<double>::quiet_NaN()));
}

// A configuration at contact, to a few 1e−12 rad: the last free and the first colliding point
// of the straight motion from `free` to `hit` (bisected), both returned. These are the
// configurations at which an answer could depend on the order FCL is asked in.
std::pair<ArmState, ArmState> contact_between(CollisionWorld& w, ArmState free, ArmState hit,
                                              const CollisionRequest& request) {
  for (int i = 0; i < 45; ++i) {
    const ArmState mid{interpolate_joints(free.q, hit.q, 0.5), 0.5 * (free.gripper + hit.gripper)};
    (w.collide(mid, request).in_collision ? hit : free) = mid;
  }
  return {free, hit};
}

// Queries of every kind at random configurations and short motions: a history for a world.
void random_history(CollisionWorld& w, RandomStream& rng, int queries) {
  for (int i = 0; i < queries; ++i) {
    const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
    ArmState t = s;
    for (int j = 0; j < 6; ++j) t.q[j] += rng.uniform(-0.05, 0.05);
    t.q = wrap_joints(t.q);
    CollisionRequest request;
    request.self = rng.uniform() < 0.8;
    request.scene = rng.uniform() < 0.8;
    MotionCheckOptions options;
    options.request = request;
    switch (rng.below(4)) {
      case 0:
        (void)w.collide(s, request);
        break;
      case 1:
        (void)w.distance(s, request);
        break;
      case 2:
        options.method = MotionCheckMethod::kExhaustive;
        (void)w.check_motion(s, t, options);
        break;
      default:
        (void)w.check_motion(s, t, options);
        break;
    }
  }
}

// The verdict and the pair of a configuration are the same whatever the world was asked
// before: a fresh world, one with a random history, a copy of it taken halfway and then used
// differently, all agree, also at configurations bisected to contact — and so do bounded motion
// checks that end there after different histories.
RC_GTEST_PROP(CollisionWorld, VerdictsDoNotDependOnWhatWasAskedBefore, (std::uint64_t seed)) {
  static const auto model = CollisionModel::make(telos::testing::tabletop_scene(6));
  RandomStream rng(seed);
  CollisionWorld used(model);
  random_history(used, rng, static_cast<int>(rng.below(40)));
  CollisionWorld copy = used;
  random_history(used, rng, static_cast<int>(rng.below(40)));
  random_history(copy, rng, static_cast<int>(rng.below(40)));
  CollisionWorld probe(model);
  std::vector<ArmState> probes;
  for (int i = 0; i < 4; ++i) {
    const ArmState a{telos::testing::random_configuration(rng), rng.uniform()};
    const ArmState b{telos::testing::random_configuration(rng), rng.uniform()};
    probes.push_back(a);
    const bool ha = probe.collide(a).in_collision;
    if (ha != probe.collide(b).in_collision) {
      const auto [free, hit] =
          ha ? contact_between(probe, b, a, {}) : contact_between(probe, a, b, {});
      probes.push_back(free);
      probes.push_back(hit);
    }
  }
  int contacts = 0;
  for (const ArmState& s : probes) {
    CollisionWorld fresh(model);
    const CollisionResult f = fresh.collide(s);
    for (CollisionWorld* w : {&used, &copy}) {
      const CollisionResult c = w->collide(s);
      RC_ASSERT(c.in_collision == f.in_collision);
      RC_ASSERT(c.pair.a == f.pair.a);
      RC_ASSERT(c.pair.b == f.pair.b);
    }
    // A bounded motion check that ends at `s` (its one sample), after different histories: a
    // step too short for a second sample, from a free point next to it.
    ArmState before = s;
    before.q[0] += 1e-7;
    before.q = wrap_joints(before.q);
    if (fresh.collide(before).in_collision) continue;
    const MotionCheckResult m_fresh = CollisionWorld(model).check_motion(before, s);
    RC_ASSERT(m_fresh.samples == 1);
    RC_ASSERT(m_fresh.in_collision == f.in_collision);
    for (CollisionWorld* w : {&used, &copy}) {
      const MotionCheckResult m = w->check_motion(before, s);
      RC_ASSERT(m.in_collision == f.in_collision);
      RC_ASSERT(m.pair.a == f.pair.a);
      RC_ASSERT(m.pair.b == f.pair.b);
    }
    contacts += f.in_collision ? 1 : 0;
  }
  RC_CLASSIFY(probes.size() > 4, "with contact configurations");
  RC_CLASSIFY(contacts > 0, "with motions ending in collision");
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
