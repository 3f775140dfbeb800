// Sweep throughput with a CPU-bound toy trial on 1 and 2 threads (parallel efficiency), and the
// database's cost per stored trial by batch size.
//   build/release/bench/sweep_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "process_cpu.hpp"
#include "scenarios/sweep/toy_trial_runner.hpp"
#include "telos/scenarios/sweep_runner.hpp"

namespace {

using namespace telos::scenarios;

std::filesystem::path bench_db(const char* name) {
  auto path = std::filesystem::temp_directory_path() / name;
  for (const char* suffix : {"", "-wal", "-shm"}) {
    std::filesystem::remove(path.string() + suffix);
  }
  return path;
}

// 4 cells x 50 trials of about 1 ms each (500 000 RandomStream draws).
constexpr std::size_t kSpin = 500000;

SweepSpec toy_spec(const TrialRunner& runner) {
  SweepSpec spec;
  spec.scenario_hash = runner.scenario_hash();
  spec.grid.add_axis(parse_grid_axis("inference.delta=0,0.1"));
  spec.grid.add_axis(parse_grid_axis("inference.beta=1,2"));
  spec.trials = 50;
  return spec;
}

using telos::bench::process_cpu_s;

double sweep_seconds(const TrialRunner& runner, std::size_t threads) {
  const auto path = bench_db("telos_sweep_bench.db");
  auto db = ResultsDatabase::open(path);
  SweepOptions options;
  options.threads = threads;
  options.progress_stream = nullptr;
  const auto start = std::chrono::steady_clock::now();
  const auto report = run_sweep(runner, toy_spec(runner), db, options);
  const auto stop = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(report.ran);
  return std::chrono::duration<double>(stop - start).count();
}

void BM_SweepThroughput(benchmark::State& state) {
  const testing::ToyTrialRunner runner(testing::ToyOptions{.spin = kSpin});
  const auto threads = static_cast<std::size_t>(state.range(0));
  std::size_t trials = 0;
  for (auto _ : state) {
    state.SetIterationTime(sweep_seconds(runner, threads));
    trials += 200;
  }
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepThroughput)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond);

// The engine's own cost per trial: trials that do no work but report the simulation's ~90
// metrics, so the time is dispatch + the writer's inserts and commits.
void BM_SweepOverheadPerTrial(benchmark::State& state) {
  const testing::ToyTrialRunner runner(testing::ToyOptions{.paper_metrics = true});
  std::size_t trials = 0;
  for (auto _ : state) {
    state.SetIterationTime(sweep_seconds(runner, 2));
    trials += 200;
  }
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(trials), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SweepOverheadPerTrial)->UseManualTime()->Unit(benchmark::kMillisecond);

// Both thread counts back to back, so the ratio sees the same machine load. On a loaded
// machine the wall-clock ratio only shows the cores it got; the CPU-time ratio (CPU per trial
// on 1 thread over CPU per trial on 2) shows what parallel running itself costs (locks, the
// writer, cache sharing) and is the efficiency to expect on two idle cores.
void BM_ParallelEfficiency(benchmark::State& state) {
  const testing::ToyTrialRunner runner(testing::ToyOptions{.spin = kSpin});
  double one = 0.0;
  double two = 0.0;
  double cpu_one = 0.0;
  double cpu_two = 0.0;
  for (auto _ : state) {
    double cpu = process_cpu_s();
    one += sweep_seconds(runner, 1);
    cpu_one += process_cpu_s() - cpu;
    cpu = process_cpu_s();
    two += sweep_seconds(runner, 2);
    cpu_two += process_cpu_s() - cpu;
  }
  state.counters["speedup"] = one / two;
  state.counters["efficiency_pct"] = 100.0 * one / (2.0 * two);
  state.counters["cpu_efficiency_pct"] = 100.0 * cpu_one / cpu_two;
}
BENCHMARK(BM_ParallelEfficiency)->Iterations(3)->Unit(benchmark::kMillisecond);

// The cost of storing one trial with the simulation's ~90 metrics, by transaction size
// (1e6 / items_per_second = microseconds per stored trial).
void BM_DatabaseWrite(benchmark::State& state) {
  const auto batch_size = static_cast<std::size_t>(state.range(0));
  const testing::ToyTrialRunner runner(testing::ToyOptions{.paper_metrics = true});
  auto outcome = runner.run({{"inference.delta", "0.1"}, {"inference.beta", "2"}}, 7);
  const auto path = bench_db("telos_sweep_write_bench.db");
  auto db = ResultsDatabase::open(path);
  SweepSpec spec;
  spec.scenario_hash = "bench";
  spec.trials = 1u << 30;
  db.begin_sweep(spec, "bench");
  std::vector<TrialRecord> batch(batch_size);
  std::size_t next = 0;
  for (auto _ : state) {
    for (auto& r : batch) r = {0, next++, 1, outcome.status, outcome.metrics};
    db.write_trials(batch);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(next));
  state.counters["metrics_per_trial"] = static_cast<double>(outcome.metrics.size());
}
BENCHMARK(BM_DatabaseWrite)->Arg(1)->Arg(16)->Arg(256)->Unit(benchmark::kMicrosecond);

}  // namespace
