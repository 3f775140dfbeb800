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
