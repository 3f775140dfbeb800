// A whole trial of the default scenario, the cost of each phase of its tick, and how a tick's
// cost grows with the number of goals and of obstacles.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace {

using telos::scenarios::Simulation;

const Simulation& default_simulation() {
  static const Simulation sim(
      telos::scenarios::load_scenario(TELOS_SOURCE_DIR "/scenarios/paper/task2-joystick.yaml",
                                      {telos::scenarios::parse_override("trial.time_limit_s=30")}));
  return sim;
}

// 3000 ticks of the whole pipeline (FK, operator + interface, potential field, four
// estimators, blending, DLS, FCL motion check, trace row): a 30 s trial. The tick loop goes on
// after the operator completes the task, so every iteration is exactly 3000 ticks.
class NullSink final : public telos::TraceSink {
 public:
  void begin(std::span<const telos::TraceColumn>) override {}
  void write_row(std::span<const telos::TraceValue> row) override {
    benchmark::DoNotOptimize(row.data());
  }
};

void BM_Trial30s(benchmark::State& state) {
  const Simulation& sim = default_simulation();
  NullSink sink;
  sim.kernel().begin_trace(sink);
  for (auto _ : state) {
    auto ctx = sim.make_context(static_cast<std::uint64_t>(state.iterations()));
    while (ctx.tick() < 3000) {
      const auto status = sim.kernel().step(ctx, &sink);
      if (status.kind == telos::KernelStatus::Kind::kFailed) state.SkipWithError("trial failed");
    }
    benchmark::DoNotOptimize(ctx.state().plant.arm);
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      30.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Trial30s)->Unit(benchmark::kMillisecond);

// The cost of each phase: 30 s trials with every update timed, as nanoseconds per tick.
class PhaseTimer final : public telos::StepObserver {
 public:
  explicit PhaseTimer(std::size_t n) : ns(n, 0.0) {}
  void before_update(std::size_t) override { t0_ = std::chrono::steady_clock::now(); }
  void after_update(std::size_t i) override {
    ns[i] +=
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0_).count();
  }
  std::vector<double> ns;

 private:
  std::chrono::steady_clock::time_point t0_;
};

void BM_PhaseProfile(benchmark::State& state) {
  const Simulation& sim = default_simulation();
  const auto& kernel = sim.kernel();
  PhaseTimer timer(kernel.size());
  std::int64_t ticks = 0;
  for (auto _ : state) {
    auto ctx = sim.make_context(static_cast<std::uint64_t>(state.iterations()));
    while (ctx.tick() < 3000) {
      (void)kernel.step(ctx, nullptr, &timer);
      ++ticks;
    }
  }
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    state.counters[kernel.component(i).name() + "_ns"] =
        benchmark::Counter(timer.ns[i] / static_cast<double>(ticks));
  }
}
BENCHMARK(BM_PhaseProfile)->Unit(benchmark::kMillisecond)->Iterations(5);

// The default scenario with `extra_goals` free goals and `obstacles` boxes added at fixed
// random places in front of the arm (away from its start), and straight-line references (OMPL
// plans for a thousand goals would only time the planner).
std::unique_ptr<const Simulation> grown_simulation(int extra_goals, int obstacles) {
  auto scenario = telos::scenarios::load_scenario(
      TELOS_SOURCE_DIR "/scenarios/paper/task2-joystick.yaml",
      {telos::scenarios::parse_override("trial.time_limit_s=30"),
       telos::scenarios::parse_override("planner.name=straight-line")});
  const telos::models::Scene& scene = scenario.scene;
  std::vector<telos::models::SceneObject> objects = scene.objects();
  std::vector<telos::models::SceneGoal> goals = scene.goals();
  telos::RandomStream rng(20);
  for (int i = 0; i < obstacles; ++i) {
    telos::models::SceneObject o;
    o.name = "obstacle_" + std::to_string(i);
    o.kind = telos::models::ShapeKind::kBox;
    o.size = telos::Vec3(0.03, 0.03, 0.03);
    // On a ring 0.75–0.95 m out, left of and behind the arm: in the scene, rarely in the way.
    const double angle = rng.uniform(1.2, 4.0);
    const double r = rng.uniform(0.75, 0.95);
    o.pose.position = telos::Vec3(r * std::cos(angle), r * std::sin(angle), rng.uniform(0.02, 0.5));
    objects.push_back(o);
  }
  for (int i = 0; i < extra_goals; ++i) {
    telos::models::SceneGoal g;
    g.goal.name = "extra_" + std::to_string(i);
    g.goal.pose.position =
        telos::Vec3(rng.uniform(0.25, 0.65), rng.uniform(-0.5, 0.5), rng.uniform(0.05, 0.45));
    g.goal.pose.orientation = goals.front().goal.pose.orientation;
    goals.push_back(g);
  }
  scenario.scene =
      telos::models::Scene(scene.table(), std::move(objects), std::move(goals), "benchmark scene");
  return std::make_unique<const Simulation>(std::move(scenario));
}

// Ticks per second of a 30 s trial (3000 ticks, no trace), per tick.
void run_ticks(benchmark::State& state, const Simulation& sim) {
  std::int64_t ticks = 0;
  for (auto _ : state) {
    auto ctx = sim.make_context(static_cast<std::uint64_t>(state.iterations()));
    while (ctx.tick() < 3000) {
      const auto status = sim.kernel().step(ctx);
      if (status.kind == telos::KernelStatus::Kind::kFailed) state.SkipWithError("trial failed");
      ++ticks;
    }
    benchmark::DoNotOptimize(ctx.state().plant.arm);
  }
  state.SetItemsProcessed(ticks);
  state.counters["tick_us"] = benchmark::Counter(
      static_cast<double>(ticks) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Tick cost against the number of goals (the task's three cups plus free goals), and against
// the number of obstacles (small boxes besides the cups). Names: BM_Tick/goals:N,
// BM_Tick/obstacles:N.
void BM_TickGoals(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  static std::map<int, std::unique_ptr<const Simulation>> sims;
  auto& sim = sims[n];
  if (!sim) sim = grown_simulation(n - 3, 0);
  run_ticks(state, *sim);
}
BENCHMARK(BM_TickGoals)
    ->Name("BM_Tick")
    ->ArgName("goals")
    ->Arg(4)
    ->Arg(16)
    ->Arg(64)
    ->Arg(256)
    ->Arg(1000)
    ->Unit(benchmark::kMillisecond);

void BM_TickObstacles(benchmark::State& state) {
  const auto n = static_cast<int>(state.range(0));
  static std::map<int, std::unique_ptr<const Simulation>> sims;
  auto& sim = sims[n];
  if (!sim) sim = grown_simulation(0, n);
  run_ticks(state, *sim);
}
BENCHMARK(BM_TickObstacles)
    ->Name("BM_Tick")
    ->ArgName("obstacles")
    ->Arg(0)
    ->Arg(4)
    ->Arg(16)
    ->Arg(64)
    ->Unit(benchmark::kMillisecond);

}  // namespace
