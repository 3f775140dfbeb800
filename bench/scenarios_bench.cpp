// A whole trial of the default scenario, and the cost of each phase of its tick.
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"

namespace {

using telos::scenarios::Simulation;

const Simulation& default_simulation() {
  // A 30 s trial that runs to its limit: the operator wants a goal it cannot finish in time is
  // not needed; the scenario's limit is simply set to 30 s and the task may end earlier.
  static const Simulation sim(
      telos::scenarios::load_scenario(TELOS_SOURCE_DIR "/scenarios/paper/task2-joystick.yaml",
                                      {telos::scenarios::parse_override("trial.time_limit_s=30")}));
  return sim;
}

void BM_Trial30s(benchmark::State& state) {
  const Simulation& sim = default_simulation();
  std::int64_t ticks = 0;
  for (auto _ : state) {
    const auto r = sim.run(static_cast<std::uint64_t>(state.iterations()));
    ticks += r.task.ticks;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ticks_per_trial"] =
      benchmark::Counter(static_cast<double>(ticks) / static_cast<double>(state.iterations()));
  state.counters["ticks_per_s"] =
      benchmark::Counter(static_cast<double>(ticks), benchmark::Counter::kIsRate);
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
    const std::int64_t end = ctx.clock().ticks(30.0);
    while (ctx.tick() < end) {
      const auto status = kernel.step(ctx, nullptr, &timer);
      ++ticks;
      if (!status.running()) break;
    }
  }
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    state.counters[kernel.component(i).name() + "_ns"] =
        benchmark::Counter(timer.ns[i] / static_cast<double>(ticks));
  }
}
BENCHMARK(BM_PhaseProfile)->Unit(benchmark::kMillisecond)->Iterations(5);

}  // namespace
