// A whole trial of the default scenario, and the cost of each phase of its tick.
#include <benchmark/benchmark.h>

#include <chrono>
#include <vector>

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

}  // namespace
