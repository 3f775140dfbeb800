// Collision queries of the arm in a tabletop scene of 6 objects (+ the table).
#include <benchmark/benchmark.h>

#include <vector>

#include "models/robot/arm_test_support.hpp"
#include "models/world/scene_test_support.hpp"
#include "telos/models/world/collision_world.hpp"

namespace telos::models {
namespace {

// Collision-free configurations, so that every query checks every pair (no early exit).
std::vector<ArmState> free_states(CollisionWorld& w, int n) {
  RandomStream rng(11);
  std::vector<ArmState> out;
  while (static_cast<int>(out.size()) < n) {
    const ArmState s{telos::testing::random_configuration(rng), rng.uniform()};
    if (!w.collide(s).in_collision) out.push_back(s);
  }
  return out;
}

void BM_CollisionQuery(benchmark::State& state) {
  // Pose update from FK + arm vs scene + self-collision of non-adjacent bodies.
  CollisionWorld w(telos::testing::tabletop_scene(6));
  const auto states = free_states(w, 256);
  std::size_t i = 0;
  for (auto _ : state) {
    const CollisionResult r = w.collide(states[i++ & 255]);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_CollisionQuery);

void BM_DistanceQuery(benchmark::State& state) {
  CollisionWorld w(telos::testing::tabletop_scene(6));
  const auto states = free_states(w, 256);
  std::size_t i = 0;
  for (auto _ : state) {
    const DistanceResult r = w.distance(states[i++ & 255]);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_DistanceQuery);

void BM_CheckTick(benchmark::State& state) {
  // One simulation tick at full joint speed (every joint at its limit for 10 ms).
  CollisionWorld w(telos::testing::tabletop_scene(6));
  const auto states = free_states(w, 256);
  const JointLimits l;
  std::size_t i = 0;
  for (auto _ : state) {
    const ArmState& from = states[i++ & 255];
    ArmState to = from;
    to.q = wrap_joints(from.q + 0.01 * l.max_speed);
    auto e = w.check_tick(from, to, 0);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_CheckTick);

// A trial's ticks: the arm moves on at a third of its joint speed limits, turning now and then
// and backing off what it would hit, so that each tick starts where the last one ended and the
// distance bounds of one tick serve the next (the hand passes near the table and the objects).
void BM_CheckTickSequence(benchmark::State& state) {
  CollisionWorld w(telos::testing::tabletop_scene(6));
  CollisionWorld probe = w;
  const JointLimits l;
  RandomStream rng(7);
  std::vector<std::pair<ArmState, ArmState>> ticks;
  ArmState arm = free_states(probe, 1).front();
  Joints rate = Joints::Zero();
  while (ticks.size() < 4096) {
    if (ticks.size() % 200 == 0) {
      for (int j = 0; j < 6; ++j) rate[j] = rng.uniform(-1.0, 1.0) * l.max_speed[j] / 3.0;
    }
    const ArmState to{wrap_joints(arm.q + 0.01 * rate), arm.gripper};
    ticks.emplace_back(arm, to);
    if (probe.check_motion(arm, to).in_collision) {
      rate = -rate;
    } else {
      arm = to;
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [from, to] = ticks[i++ & 4095];
    auto e = w.check_tick(from, to, 0);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_CheckTickSequence);

void BM_CopyWorld(benchmark::State& state) {
  const CollisionWorld w(telos::testing::tabletop_scene(6));
  for (auto _ : state) {
    CollisionWorld copy = w;
    benchmark::DoNotOptimize(copy);
  }
}
BENCHMARK(BM_CopyWorld);

}  // namespace
}  // namespace telos::models
