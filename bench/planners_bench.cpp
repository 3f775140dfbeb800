// Inverse kinematics per goal and whole reference plans on the tabletop scene (4 objects).
#include <benchmark/benchmark.h>

#include "planners/plan_test_support.hpp"

namespace telos::planners {
namespace {

const std::shared_ptr<const models::CollisionModel>& model() {
  static const auto m = models::CollisionModel::make(telos::testing::tabletop_scene(4));
  return m;
}

void BM_IkPerGoal(benchmark::State& state) {
  // IK to each goal's approach pose with collision filtering, as the planner runs it.
  const InverseKinematics ik;
  models::CollisionWorld world(model());
  const auto& goals = model()->scene().goals();
  std::size_t i = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    Pose approach = goals[i++ % goals.size()].goal.pose;
    approach.position -= 0.10 * approach.rotation().col(2);
    RandomStream rng(seed++);
    const IkResult r = ik.solve(approach, telos::testing::home_configuration(), rng, &world);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_IkPerGoal)->Unit(benchmark::kMicrosecond);

// A full plan (IK, planner, simplification, straight approach, timing) to goal `range(0)`.
void BM_Plan(benchmark::State& state, const char* planner_name, bool simplify) {
  const ReferencePlanner planner(model());
  const auto goal = static_cast<std::size_t>(state.range(0));
  std::uint64_t seed = 1;
  int exact = 0;
  int plans = 0;
  for (auto _ : state) {
    PlanRequest r = telos::testing::goal_request(model()->scene(), goal, seed++);
    r.planner = planner_name;
    r.simplify = simplify;
    const PlanResult result = planner.plan(r);
    exact += result.status == PlanStatus::kExact ? 1 : 0;
    ++plans;
    benchmark::DoNotOptimize(result);
  }
  state.counters["exact"] = static_cast<double>(exact) / plans;
}
BENCHMARK_CAPTURE(BM_Plan, RRTConnect, "RRTConnect", true)
    ->DenseRange(0, 4)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK_CAPTURE(BM_Plan, RRTConnect_unsimplified, "RRTConnect", false)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK_CAPTURE(BM_Plan, RRT, "RRT", true)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_Plan, BiEST, "BiEST", true)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK_CAPTURE(BM_Plan, LazyPRM, "LazyPRM", true)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);
BENCHMARK_CAPTURE(BM_Plan, RRTstar, "RRTstar", true)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

}  // namespace
}  // namespace telos::planners
