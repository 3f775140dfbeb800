// A collision check of a collision-free configuration, as the simulation runs every tick,
// allocates no heap memory: this binary counts every global operator new.
#include <gtest/gtest.h>

#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "models/world/scene_test_support.hpp"
#include "support/counting_new.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::models {
namespace {

TEST(CollisionAllocation, FreeTicksAllocateNothing) {
  CollisionWorld w(telos::testing::tabletop_scene(6));
  RandomStream rng(5);
  const JointLimits l;
  // Pairs (from, to) one tick at full speed apart, both collision-free.
  std::vector<std::pair<ArmState, ArmState>> ticks;
  while (ticks.size() < 200) {
    const ArmState from{telos::testing::random_configuration(rng), 0.2};
    ArmState to = from;
    to.q = wrap_joints(from.q + 0.01 * l.max_speed);
    if (!w.check_motion(from, to).in_collision && !w.collide(from).in_collision) {
      ticks.emplace_back(from, to);
    }
  }
  const long before = telos::test::allocation_count();
  int events = 0;
  for (const auto& [from, to] : ticks) {
    if (w.check_tick(from, to, 1)) ++events;
    if (w.collide(to).in_collision) ++events;
  }
  const long after = telos::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(events, 0);
}

}  // namespace
}  // namespace telos::models
