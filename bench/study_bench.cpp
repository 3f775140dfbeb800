// `telos study` cost: the full default study of scenarios/paper/study.yaml (12 + 12 novice,
// 3 + 3 end-user subjects, 1,680 trials) on 1 and 2 threads, the thread pool's parallel
// efficiency on real trials, and what one trial costs (building its simulation, references
// planned, versus running it).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <utility>

#include "process_cpu.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_runner.hpp"
#include "telos/scenarios/study_spec.hpp"

namespace {

namespace ts = telos::scenarios;
const std::filesystem::path kPaper =
    std::filesystem::path(TELOS_SOURCE_DIR) / "scenarios" / "paper";

void BM_StudyFull(benchmark::State& state) {
  ts::StudyOverrides overrides;
  if (state.range(1) > 0) overrides.subjects_per_cell = static_cast<std::size_t>(state.range(1));
  const ts::StudyPlan plan = ts::plan_study(ts::load_study(kPaper / "study.yaml", overrides));
  const auto db_path = std::filesystem::temp_directory_path() / "telos_study_bench.db";
  double trials = 0;
  double cpu_s = 0;  // the process's CPU time, all threads: what the load does not inflate
  for (auto _ : state) {
    std::filesystem::remove(db_path);
    auto db = ts::ResultsDatabase::open(db_path);
    ts::StudyOptions options;
    options.threads = static_cast<std::size_t>(state.range(0));
    options.progress = nullptr;
    const auto start = std::chrono::steady_clock::now();
    const double cpu_start = telos::bench::process_cpu_s();
    const auto report = ts::run_study(plan, db, options);
    cpu_s += telos::bench::process_cpu_s() - cpu_start;
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    trials += static_cast<double>(report.ran);
  }
  std::filesystem::remove(db_path);
  state.counters["trials"] = static_cast<double>(plan.trials.size());
  state.counters["trials_per_s"] = benchmark::Counter(trials, benchmark::Counter::kIsRate);
  state.counters["cpu_s"] = cpu_s / static_cast<double>(state.iterations());
  state.counters["trials_per_cpu_s"] = cpu_s > 0.0 ? trials / cpu_s : 0.0;
}
// (threads, subjects per cell; 0 = the file's 12 + 12 + 3 + 3)
BENCHMARK(BM_StudyFull)
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

using telos::bench::process_cpu_s;

// (wall s, CPU s) of one study of `plan` on `threads` threads.
std::pair<double, double> study_cost(const ts::StudyPlan& plan, std::size_t threads) {
  const auto db_path = std::filesystem::temp_directory_path() / "telos_study_efficiency.db";
  std::filesystem::remove(db_path);
  auto db = ts::ResultsDatabase::open(db_path);
  ts::StudyOptions options;
  options.threads = threads;
  options.progress = nullptr;
  const double cpu = process_cpu_s();
  const auto start = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(ts::run_study(plan, db, options).ran);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::filesystem::remove(db_path);
  return {wall, process_cpu_s() - cpu};
}

// The thread pool's parallel efficiency on real trials: the one-subject-per-cell study (224
// trials) on 1 thread, then on 2, back to back. cpu_efficiency_pct = CPU time on 1 thread over
// CPU time on 2 (what running in parallel itself costs: locks, the ordered hand-over, cache
// sharing; the figure to expect on two idle cores), efficiency_pct = wall time on 1 over twice
// the wall time on 2 (only meaningful on an idle machine).
void BM_StudyParallelEfficiency(benchmark::State& state) {
  ts::StudyOverrides overrides;
  overrides.subjects_per_cell = 1;
  const ts::StudyPlan plan = ts::plan_study(ts::load_study(kPaper / "study.yaml", overrides));
  double wall_one = 0.0, cpu_one = 0.0, wall_two = 0.0, cpu_two = 0.0;
  for (auto _ : state) {
    const auto [w1, c1] = study_cost(plan, 1);
    const auto [w2, c2] = study_cost(plan, 2);
    wall_one += w1;
    cpu_one += c1;
    wall_two += w2;
    cpu_two += c2;
  }
  state.counters["cpu_efficiency_pct"] = 100.0 * cpu_one / cpu_two;
  state.counters["efficiency_pct"] = 100.0 * wall_one / (2.0 * wall_two);
  state.counters["trials_per_cpu_s"] =
      static_cast<double>(plan.trials.size() * state.iterations()) / cpu_two;
}
BENCHMARK(BM_StudyParallelEfficiency)->Iterations(1)->Unit(benchmark::kSecond);

void BM_TrialBuild(benchmark::State& state) {
  const auto path =
      kPaper / (state.range(0) == 0 ? "task3-joystick.yaml" : "task3-sip-n-puff.yaml");
  for (auto _ : state) {
    const ts::Simulation sim(ts::load_scenario(path, {{"operator.goal", "jar_left"}}));
    benchmark::DoNotOptimize(&sim);
  }
}
BENCHMARK(BM_TrialBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_TrialRun(benchmark::State& state) {
  const auto path =
      kPaper / (state.range(0) == 0 ? "task3-joystick.yaml" : "task3-sip-n-puff.yaml");
  const ts::Simulation sim(ts::load_scenario(path, {{"operator.goal", "jar_left"}}));
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(sim.run(seed++));
}
BENCHMARK(BM_TrialRun)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
