#include "telos/models/world/collision_bounds.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "models/world/scene_test_support.hpp"
#include "telos/models/robot/joint_limits.hpp"
#include "telos/models/world/collision_module.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::models {
namespace {

// The hand's levers worked out from the DH table and its box (docs/robot.md): links 2…6 are
// 0.29, e2 = 0.007, D3 + k D4 = 0.166082, 2 k D4 = 0.085563 and k D5 + D6 = 0.202782 m long
// (0.751427 m in all), and the box's corner farthest from frame 6's origin is at
// (0.0315, 0.0545, −0.16) m, 0.171938 m away. Joint 1 (a1 = 0) and joint 2 (a2 = 0.29, then
// links 3…6) both give 0.923365 m; joint 6 only the corner.
TEST(BodyMotionRadii, HandLeversFromTheDhTableAndTheBox) {
  const BodyMotionRadii r = MicoLinkShapes().motion_radii();
  const Joints& hand = r.joint[MicoLinkShapes::kHand];
  EXPECT_NEAR(hand[0], 0.923365, 2e-6);
  EXPECT_NEAR(hand[1], 0.923365, 2e-6);
  EXPECT_NEAR(hand[5], 0.171938, 2e-6);
  EXPECT_EQ(r.gripper[MicoLinkShapes::kHand], 0.0);
  // The base and the shoulder never move; the upper arm follows joints 1 and 2 only.
  EXPECT_EQ(r.joint[MicoLinkShapes::kBase], Joints::Zero());
  EXPECT_EQ(r.joint[MicoLinkShapes::kShoulder], Joints::Zero());
  EXPECT_GT(r.joint[MicoLinkShapes::kUpperArm][1], 0.29);
  EXPECT_EQ(r.joint[MicoLinkShapes::kUpperArm].tail<4>(), Eigen::Vector4d::Zero());
  EXPECT_GT(r.gripper[MicoLinkShapes::kFinger1Distal], 0.0);
}

// Self pairs see only the joints between the two bodies: upper arm (frame 2) against the hand
// (frame 6) does not close when joints 1 or 2 move.
TEST(CollisionPairs, SelfPairsIgnoreTheJointsThatMoveBothBodies) {
  const MicoLinkShapes arm;
  const CollisionPairs pairs(arm, true, 2);
  const BodyMotionRadii r = arm.motion_radii();
  bool found = false;
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const TrackedPair& t = pairs.pairs()[p];
    EXPECT_FALSE(t.self && arm.adjacent(t.arm, t.other));
    EXPECT_FALSE(!t.self && t.other == 0 && t.arm == MicoLinkShapes::kBase);  // base on table
    if (t.self && t.arm == MicoLinkShapes::kUpperArm && t.other == MicoLinkShapes::kHand) {
      found = true;
      const auto l = pairs.levers().row(static_cast<Eigen::Index>(p));
      EXPECT_EQ(l[0], 0.0);
      EXPECT_EQ(l[1], 0.0);
      for (int j = 2; j < 6; ++j) EXPECT_EQ(l[j], r.joint[MicoLinkShapes::kHand][j]);
    }
  }
  EXPECT_TRUE(found);
  // 10 arm bodies against the table, 11 against each object, and the non-adjacent self pairs.
  std::size_t self = 0;
  for (int a = 0; a < kArmBodyCount; ++a) {
    for (int b = a + 1; b < kArmBodyCount; ++b) self += arm.adjacent(a, b) ? 0 : 1;
  }
  EXPECT_EQ(pairs.size(), 10 + 2 * 11 + self);
}

// Every pair's clock closes exactly as the pair's own levers do, and a clock's pairs are the
// pairs that name it, each once, by increasing index.
TEST(CollisionPairs, PairsShareAClockExactlyWhenTheirLeversAreEqual) {
  const CollisionPairs pairs(MicoLinkShapes(), true, 6);
  std::vector<int> seen(pairs.size(), 0);
  for (std::size_t c = 0; c < pairs.clock_count(); ++c) {
    const std::size_t* begin = pairs.clock_pairs_begin(c);
    const std::size_t* end = pairs.clock_pairs_end(c);
    ASSERT_LT(begin, end);
    EXPECT_TRUE(std::is_sorted(begin, end));
    for (const std::size_t* p = begin; p != end; ++p) {
      ++seen[*p];
      EXPECT_EQ(pairs.clock_of(*p), c);
    }
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(pairs.size()));
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const auto row = pairs.levers().row(static_cast<Eigen::Index>(p));
    EXPECT_EQ(row, pairs.clock_levers().row(static_cast<Eigen::Index>(pairs.clock_of(p))));
    for (std::size_t q = 0; q < pairs.size(); ++q) {
      const bool same = row == pairs.levers().row(static_cast<Eigen::Index>(q));
      EXPECT_EQ(same, pairs.clock_of(p) == pairs.clock_of(q));
    }
  }
  // The 11 arm bodies' scene pairs share one clock each (the base's only with the objects);
  // fewer clocks than pairs in all.
  EXPECT_LT(pairs.clock_count(), pairs.size() / 2);
}

// A random point inside body `body`'s shape, in the shape's local frame.
Vec3 point_in(const LinkShape& s, RandomStream& rng) {
  if (s.kind == ShapeKind::kBox) {
    return Vec3(rng.uniform(-0.5, 0.5) * s.box_size.x(), rng.uniform(-0.5, 0.5) * s.box_size.y(),
                rng.uniform(-0.5, 0.5) * s.box_size.z());
  }
  const Vec3 dir = Vec3(rng.normal(), rng.normal(), rng.normal()).normalized();
  return Vec3(0.0, 0.0, rng.uniform(-0.5, 0.5) * s.length) + rng.uniform() * s.radius * dir;
}

// The levers bound how far any point of any body moves, for small and large changes alike.
RC_GTEST_PROP(BodyMotionRadii, NoPointMovesFartherThanItsLeversAllow, (std::uint64_t seed)) {
  const MicoLinkShapes arm;
  const MicoKinematics k;
  const BodyMotionRadii r = arm.motion_radii();
  RandomStream rng(seed);
  const ArmState a{telos::testing::random_configuration(rng), rng.uniform()};
  ArmState b = a;
  const double scale = rng.uniform() < 0.5 ? 0.02 : 3.0;
  for (int j = 0; j < 6; ++j) b.q[j] += scale * rng.uniform(-1.0, 1.0);
  b.q = wrap_joints(b.q);
  b.gripper = rng.uniform();
  ArmBodyPoses pa;
  ArmBodyPoses pb;
  arm.poses(k.link_frames(a.q), a.gripper, &pa);
  arm.poses(k.link_frames(b.q), b.gripper, &pb);
  const Joints dq = joint_difference(b.q, a.q).cwiseAbs();
  for (int i = 0; i < kArmBodyCount; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    const double bound = r.joint[ui].dot(dq) + r.gripper[ui] * std::abs(b.gripper - a.gripper);
    for (int s = 0; s < 8; ++s) {
      const Vec3 p = point_in(arm.shapes()[ui], rng);
      // The fingers' local frames change with closure: compare the same material point, which
      // sits at the same local coordinates of the (moving) phalanx.
      RC_ASSERT((pb[ui] * p - pa[ui] * p).norm() <= bound + 1e-12);
    }
  }
}

// A random scene: the table and up to eight boxes and cylinders, turned at random, in reach.
Scene random_scene(RandomStream& rng) {
  std::vector<SceneObject> objects;
  const auto count = static_cast<int>(rng.below(9));
  for (int i = 0; i < count; ++i) {
    const Vec3 centre(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), rng.uniform(0.0, 0.6));
    SceneObject o =
        rng.uniform() < 0.5
            ? telos::testing::make_box(
                  "o" + std::to_string(i),
                  Vec3(rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2), rng.uniform(0.02, 0.2)),
                  centre)
            : telos::testing::make_cylinder("o" + std::to_string(i), rng.uniform(0.01, 0.08),
                                            rng.uniform(0.02, 0.25), centre);
    o.pose.orientation = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    // Keep the arm's base clear, so that a start pose can be found.
    if (o.pose.position.head<2>().norm() < 0.15) o.pose.position.x() += 0.3;
    objects.push_back(std::move(o));
  }
  return Scene(Scene::default_table(), std::move(objects), {}, "random test scene");
}

struct SideBySide {
  int ticks = 0;
  int collisions = 0;
};

// One random trial stepped through two worlds over the same scene, one checking each tick
// exhaustively and one with bounds: every tick's answer (verdict, pair, fraction, samples) must
// be the same. Commands are joint velocities up to the speed limits that change now and then;
// a colliding tick keeps the arm where it was, as the simulation does; now and then the arm
// jumps elsewhere or the request changes.
SideBySide run_side_by_side(std::uint64_t seed) {
  RandomStream rng(seed);
  const auto model = CollisionModel::make(random_scene(rng));
  CollisionWorld exhaustive(model);
  CollisionWorld bounded(model);
  const JointLimits limits;
  const MicoKinematics kinematics;
  const std::size_t objects = model->scene().objects().size();
  const auto free_start = [&] {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
      if (!exhaustive.collide(s).in_collision) return s;
    }
    return ArmState{telos::testing::random_configuration(rng), 0.0};
  };
  ArmState arm = free_start();
  Joints rate = Joints::Zero();
  double gripper_rate = 0.0;
  MotionCheckOptions ex;
  ex.method = MotionCheckMethod::kExhaustive;
  MotionCheckOptions bo;
  SideBySide out;
  for (int tick = 0; tick < 400; ++tick) {
    if (tick % 40 == 0) {
      for (int j = 0; j < 6; ++j) rate[j] = rng.uniform(-1.0, 1.0) * limits.max_speed[j];
      gripper_rate = rng.uniform(-1.0, 1.0);
    }
    if (tick % 60 == 0) {
      CollisionRequest request;
      request.scene = rng.uniform() < 0.9;
      request.self = rng.uniform() < 0.9;
      if (objects > 0 && rng.uniform() < 0.5) request.ignore_object = rng.below(objects);
      ex.request = request;
      bo.request = request;
    }
    if (rng.uniform() < 0.01) arm = free_start();
    ArmState to{wrap_joints(arm.q + 0.01 * rate),
                std::clamp(arm.gripper + 0.01 * gripper_rate, 0.0, 1.0)};
    // Half of the ticks hand the bounded check the end's link frames, as the simulation does.
    LinkFrames to_frames;
    kinematics.link_frames(to.q, &to_frames);
    bo.to_frames = (tick / 20) % 2 == 0 ? &to_frames : nullptr;
    const MotionCheckResult e = exhaustive.check_motion(arm, to, ex);
    const MotionCheckResult b = bounded.check_motion(arm, to, bo);
    RC_ASSERT(e.in_collision == b.in_collision);
    RC_ASSERT(e.fraction == b.fraction);
    RC_ASSERT(e.samples == b.samples);
    RC_ASSERT(e.pair.a == b.pair.a);
    RC_ASSERT(e.pair.b == b.pair.b);
    RC_ASSERT(exhaustive.state().q == bounded.state().q);
    for (std::size_t i = 0; i < exhaustive.body_poses().size(); ++i) {
      RC_ASSERT(exhaustive.body_poses()[i].matrix() == bounded.body_poses()[i].matrix());
    }
    ++out.ticks;
    if (e.in_collision) {
      ++out.collisions;
      // Back off now and then, as an operator would; else keep pushing.
      if (rng.uniform() < 0.2) rate = -rate;
    } else {
      arm = to;
    }
  }
  return out;
}

RC_GTEST_PROP(CollisionBounds, BoundedChecksAnswerAsExhaustiveOnesTickByTick,
              (std::uint64_t seed)) {
  const SideBySide r = run_side_by_side(seed);
  RC_CLASSIFY(r.collisions > 0, "with collisions");
}

// The comparison above is not vacuous: these fixed trials collide on many ticks, and with more
// than one pair at once on some (where the reported pair must still agree).
TEST(CollisionBounds, SideBySideTrialsDoCollide) {
  int collisions = 0;
  int ticks = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const SideBySide r = run_side_by_side(seed);
    collisions += r.collisions;
    ticks += r.ticks;
  }
  EXPECT_EQ(ticks, 20 * 400);
  EXPECT_GT(collisions, 50);
}

// The bounds the clocks keep are those of subtracting every segment's closing from every pair
// (what the bounds did before clocks), up to rounding, through random sequences of moves, splits,
// exact bounds and changes of the watched pairs; and the least bound and the pairs within a
// margin are those of the pairs one by one.
RC_GTEST_PROP(CollisionBounds, ClocksBoundEveryPairAsSubtractingEachClosing, (std::uint64_t seed)) {
  RandomStream rng(seed);
  const CollisionPairs pairs(MicoLinkShapes(), rng.uniform() < 0.8, rng.below(7));
  const auto n = pairs.size();
  CollisionBounds bounds(pairs);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> naive(n, -kInf);
  std::vector<bool> watched(n, true);
  ArmState ref{telos::testing::random_configuration(rng), rng.uniform()};
  bounds.advance_to(ref);
  // The closing of pair p over the segment a → b, from its own levers.
  const auto closing = [&](std::size_t p, const ArmState& a, const ArmState& b) {
    Eigen::Matrix<double, 7, 1> m;
    m.head<6>() = joint_difference(b.q, a.q).cwiseAbs();
    m[6] = std::abs(b.gripper - a.gripper);
    return pairs.levers().row(static_cast<Eigen::Index>(p)).dot(m);
  };
  const auto near_equal = [](double x, double y) {
    return x == y || std::abs(x - y) <= 1e-9 * std::max(1.0, std::abs(y));
  };
  for (int step = 0; step < 60; ++step) {
    ArmState to = ref;
    const double scale = rng.uniform() < 0.2 ? 3.0 : 0.02;
    for (int j = 0; j < 6; ++j) to.q[j] += scale * rng.uniform(-1.0, 1.0);
    to.q = wrap_joints(to.q);
    to.gripper = std::clamp(to.gripper + rng.uniform(-0.1, 0.1), 0.0, 1.0);
    if (rng.uniform() < 0.2) {
      bounds.advance_to(to);
      for (std::size_t p = 0; p < n; ++p) naive[p] -= closing(p, ref, to);
      ref = to;
    } else {
      bounds.measure(to);
      // The least bound once the segment is committed, against the pairs one by one.
      double least = kInf;
      for (std::size_t p = 0; p < n; ++p) {
        if (watched[p]) least = std::min(least, naive[p] - closing(p, ref, to));
      }
      RC_ASSERT(near_equal(bounds.least_after_closing(), least));
      const int parts = 1 + static_cast<int>(rng.below(4));
      bounds.split_closing(parts);
      const Joints dq = joint_difference(to.q, ref.q);
      for (int k = 1; k <= parts; ++k) {
        const double f = static_cast<double>(k) / parts;
        const ArmState s{wrap_joints(ref.q + f * dq), ref.gripper + f * (to.gripper - ref.gripper)};
        bounds.commit(s);
      }
      for (std::size_t p = 0; p < n; ++p) naive[p] -= closing(p, ref, to);
      ref = bounds.reference();
    }
    for (int i = 0; i < 5; ++i) {
      const std::size_t p = rng.below(n);
      const double d = rng.uniform(-0.01, 0.3);
      bounds.set(p, d);
      naive[p] = d;
    }
    if (rng.uniform() < 0.3) {
      const std::size_t p = rng.below(n);
      watched[p] = !watched[p];
      bounds.watch(p, watched[p]);
    }
    for (std::size_t p = 0; p < n; ++p) {
      RC_ASSERT(near_equal(bounds.lower(p), naive[p]));
      RC_ASSERT(bounds.watched(p) == watched[p]);
    }
    const double margin = rng.uniform(0.0, 0.2);
    const std::vector<std::size_t>& within = bounds.pairs_within(margin);
    std::vector<int> count(n, 0);
    for (const std::size_t p : within) {
      ++count[p];
      RC_ASSERT(watched[p]);
      RC_ASSERT(naive[p] <= margin + 1e-9);
    }
    for (std::size_t p = 0; p < n; ++p) {
      RC_ASSERT(count[p] <= 1);
      if (watched[p] && naive[p] < margin - 1e-9) RC_ASSERT(count[p] == 1);
    }
  }
  bounds.clear();
  for (std::size_t p = 0; p < n; ++p) RC_ASSERT(bounds.lower(p) == -kInf);
}

// The two bodies of pair `p` of `w`'s model at `w`'s state: the arm body, then the other.
std::pair<ConvexBody, ConvexBody> bodies_of(const CollisionWorld& w, std::size_t p) {
  const CollisionModel& m = w.model();
  const TrackedPair& t = m.pairs().pairs()[p];
  ConvexBody a = m.arm_bodies()[static_cast<std::size_t>(t.arm)];
  a.pose = w.body_poses()[static_cast<std::size_t>(t.arm)];
  ConvexBody b;
  if (t.self) {
    b = m.arm_bodies()[static_cast<std::size_t>(t.other)];
    b.pose = w.body_poses()[static_cast<std::size_t>(t.other)];
  } else {
    b = m.scene_bodies()[static_cast<std::size_t>(t.other)];
  }
  return {a, b};
}

struct SkipCount {
  int skipped = 0;  // (tick, pair) a bounded check skipped without a look, its bound under 5 cm
  int close = 0;    // of them, with FCL's distance under 2 cm at the tick's end
};

// On random trials that reach contact, a pair a bounded check skips over a whole tick (its bound
// at the tick's start less its clock's closing over the tick still above the margin) is more
// than the margin apart, and free for FCL's collision test, at every point of the tick checked:
// the tick's end and two points on the way. (Pairs whose bound says 5 cm or more are left out:
// FCL is slow, and that the clocks bound every pair as its own closings do is the property
// above.) The arm follows random joint velocities, keeps its place when a tick collides, and
// jumps now and then.
SkipCount check_skipped_pairs(std::uint64_t seed) {
  RandomStream rng(seed);
  const auto model = CollisionModel::make(random_scene(rng));
  CollisionWorld bounded(model);
  CollisionWorld probe(model);
  const CollisionNarrowphase& fcl = CollisionModule::narrowphase();
  const CollisionPairs& pairs = model->pairs();
  const JointLimits limits;
  const auto free_start = [&] {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
      if (!probe.collide(s).in_collision) return s;
    }
    return ArmState{telos::testing::random_configuration(rng), 0.0};
  };
  const auto segment = [](const ArmState& a, const ArmState& b) {
    Eigen::Matrix<double, 7, 1> m;
    m.head<6>() = joint_difference(b.q, a.q).cwiseAbs();
    m[6] = std::abs(b.gripper - a.gripper);
    return m;
  };
  ArmState arm = free_start();
  Joints rate = Joints::Zero();
  SkipCount count;
  std::vector<double> before(pairs.size());
  for (int tick = 0; tick < 200; ++tick) {
    if (tick % 40 == 0) {
      for (int j = 0; j < 6; ++j) rate[j] = rng.uniform(-1.0, 1.0) * limits.max_speed[j];
    }
    if (rng.uniform() < 0.01) arm = free_start();
    const ArmState to{wrap_joints(arm.q + 0.01 * rate), arm.gripper};
    // Each pair's bound at the tick's end if nothing were looked at: its bound now, less its
    // closing from the bounds' reference to `arm` and over the tick.
    const CollisionBounds& b = bounded.bounds();
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      const auto l = pairs.levers().row(static_cast<Eigen::Index>(p));
      const double back = b.has_reference() ? l.dot(segment(b.reference(), arm)) : 0.0;
      before[p] = b.lower(p) - back - l.dot(segment(arm, to));
    }
    const MotionCheckResult m = bounded.check_motion(arm, to);
    for (std::size_t p = 0; p < pairs.size(); ++p) {
      if (!provably_apart(before[p]) || !(before[p] < 0.05)) continue;
      ++count.skipped;
      for (const double f : {1.0 / 3.0, 2.0 / 3.0, 1.0}) {
        probe.set_state({f == 1.0 ? to.q : wrap_joints(arm.q + f * joint_difference(to.q, arm.q)),
                         arm.gripper});
        const auto [x, y] = bodies_of(probe, p);
        RC_ASSERT(!fcl.collide(x, y));
        const double distance = fcl.distance(x, y).distance;
        RC_ASSERT(distance > 1e-3 - 1e-6);
        RC_ASSERT(distance >= before[p] - 1e-6);
        if (f == 1.0 && distance < 0.02) ++count.close;
      }
    }
    if (!m.in_collision)
      arm = to;
    else if (rng.uniform() < 0.2)
      rate = -rate;
  }
  return count;
}

struct CertificateCount {
  int near = 0;       // pairs FCL found within the margin (or touching)
  int certified = 0;  // pairs a certificate showed apart

  CertificateCount& operator+=(const CertificateCount& o) {
    near += o.near;
    certified += o.certified;
    return *this;
  }
};

// The certificates a bounded check tries before FCL (`separation_along` a pair's last axis, then
// `separation_lower_bound` with it as the hint) never claim separation for a pair FCL finds
// within the margin, whatever the direction they are given: none, a random one, or FCL's own from
// a nearby configuration (as a bounded check keeps it from tick to tick). Configurations are
// random and, half of them, bisected to contact and then moved by up to a few millimetres, so
// that many pairs are near.
CertificateCount check_certificates(std::uint64_t seed) {
  RandomStream rng(seed);
  const auto model = CollisionModel::make(random_scene(rng));
  CollisionWorld w(model);
  const CollisionNarrowphase& fcl = CollisionModule::narrowphase();
  CertificateCount count;
  for (int trial = 0; trial < 6; ++trial) {
    ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
    if (rng.uniform() < 0.5) {
      // To contact along the straight path to another configuration, then a little off it.
      ArmState free = s;
      ArmState hit{telos::testing::random_configuration(rng), rng.uniform()};
      if (!w.collide(free).in_collision && w.collide(hit).in_collision) {
        for (int i = 0; i < 40; ++i) {
          const ArmState mid{interpolate_joints(free.q, hit.q, 0.5),
                             0.5 * (free.gripper + hit.gripper)};
          (w.collide(mid).in_collision ? hit : free) = mid;
        }
        s = free;
        for (int j = 0; j < 6; ++j) s.q[j] += rng.uniform(-0.01, 0.01);
        s.q = wrap_joints(s.q);
      }
    }
    // A nearby configuration whose FCL directions serve as the hints.
    ArmState before = s;
    for (int j = 0; j < 6; ++j) before.q[j] += rng.uniform(-0.02, 0.02);
    before.q = wrap_joints(before.q);
    w.set_state(before);
    std::vector<Vec3> last(model->pairs().size());
    for (std::size_t p = 0; p < last.size(); ++p) {
      const auto [a, b] = bodies_of(w, p);
      const NarrowphaseDistance d = fcl.separation_hint(a, b);
      last[p] = d.point_b - d.point_a;
    }
    w.set_state(s);
    for (std::size_t p = 0; p < last.size(); ++p) {
      const auto [a, b] = bodies_of(w, p);
      const double distance = fcl.distance(a, b).distance;
      const bool touching = fcl.collide(a, b);
      const bool near = touching || !(distance > 1e-3);
      count.near += near ? 1 : 0;
      const Vec3 random_axis(rng.normal(), rng.normal(), rng.normal());
      for (const Vec3& hint : {Vec3(Vec3::Zero()), random_axis, last[p]}) {
        Vec3 axis = Vec3::Zero();
        const double bound = separation_lower_bound(a, b, hint, &axis);
        RC_ASSERT(!(near && provably_apart(bound)));
        // The axis that gave it gives it again alone, and no single axis says more.
        if (!axis.isZero()) RC_ASSERT(separation_along(a, b, axis) == bound);
        RC_ASSERT(!(near && provably_apart(separation_along(a, b, hint))));
        RC_ASSERT(!(separation_along(a, b, hint) > bound));
        // A lower bound: never above FCL's distance (a distance between points of the bodies).
        if (!touching && distance >= 0.0) RC_ASSERT(bound <= distance + 1e-9);
        count.certified += provably_apart(bound) ? 1 : 0;
      }
    }
  }
  return count;
}

RC_GTEST_PROP(SeparationLowerBound, NeverCertifiesAPairFclFindsWithinTheMargin,
              (std::uint64_t seed)) {
  RC_CLASSIFY(check_certificates(seed).near > 0, "with pairs within the margin");
}

// The property above is not vacuous: its configurations put many pairs within the margin, and
// the certificate shows most of the others apart without FCL.
TEST(SeparationLowerBound, CertificateTrialsReachContact) {
  CertificateCount total;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) total += check_certificates(seed);
  EXPECT_GT(total.near, 50);
  EXPECT_GT(total.certified, 1000);
}
RC_GTEST_PROP(CollisionBounds, APairSkippedOverATickIsNeverWithinTheMarginOnIt,
              (std::uint64_t seed)) {
  RC_CLASSIFY(check_skipped_pairs(seed).close > 0, "with skipped pairs under 2 cm");
}

// The property above is not vacuous: its trials skip many pairs, some of them within 2 cm.
TEST(CollisionBounds, SkippedPairTrialsComeClose) {
  SkipCount total;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const SkipCount c = check_skipped_pairs(seed);
    total.skipped += c.skipped;
    total.close += c.close;
  }
  EXPECT_GT(total.skipped, 10000);
  EXPECT_GT(total.close, 40);
}

// Two unit boxes 0.5 m apart along x: every axis the bound tries is exact along x (0.5 m); a hint
// along the centres' offset gives the same, a hint across it nothing better.
TEST(SeparationLowerBound, BoxesApartAlongAnAxisGiveTheirGap) {
  ConvexBody a;
  a.kind = ShapeKind::kBox;
  a.half = Vec3(0.5, 0.5, 0.5);
  ConvexBody b = a;
  b.pose.translation() = Vec3(1.5, 0.0, 0.0);
  EXPECT_NEAR(separation_lower_bound(a, b, Vec3::Zero()), 0.5, 1e-15);
  EXPECT_NEAR(separation_lower_bound(a, b, Vec3(0.0, 1.0, 0.0)), 0.5, 1e-15);
  // An upright capsule (radius 0.1, half length 0.2) centred 1 m above a's centre: its lowest
  // point is 1.0 − 0.2 − 0.1 = 0.7 m up, 0.2 m above a's top face.
  ConvexBody c;
  c.kind = ShapeKind::kCapsule;
  c.radius = 0.1;
  c.half_length = 0.2;
  c.pose.translation() = Vec3(0.0, 0.0, 1.0);
  EXPECT_NEAR(separation_lower_bound(a, c, Vec3(0.0, 0.0, 1.0)), 0.2, 1e-15);
}

// After a free tick the bounded world has not moved its FCL bodies, yet every query sees the
// new state: poses, collide and distance agree with a world set there directly.
TEST(CollisionBounds, QueriesAfterABoundedTickSeeItsState) {
  CollisionWorld bounded(telos::testing::tabletop_scene(4));
  CollisionWorld direct(telos::testing::tabletop_scene(4));
  const Joints home = (Joints() << 4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233).finished();
  const ArmState from{home, 0.0};
  ArmState to = from;
  to.q[0] += 0.005;
  ASSERT_FALSE(bounded.check_motion(from, to).in_collision);
  ASSERT_FALSE(bounded.check_motion(to, from).in_collision);
  ASSERT_FALSE(bounded.check_motion(from, to).in_collision);
  direct.set_state(to);
  EXPECT_EQ(bounded.state().q, to.q);
  for (std::size_t i = 0; i < bounded.body_poses().size(); ++i) {
    EXPECT_TRUE(bounded.body_poses()[i].isApprox(direct.body_poses()[i], 0.0));
  }
  EXPECT_EQ(bounded.distance().distance, direct.distance().distance);
  // Every bound is known and positive: the last two ticks needed no exact query.
  for (std::size_t p = 0; p < bounded.bounds().size(); ++p) {
    EXPECT_GT(bounded.bounds().lower(p), 0.0);
  }
}

}  // namespace
}  // namespace telos::models
