// `telos study` cost: the full default study of scenarios/paper/study.yaml (12 + 12 novice,
// 3 + 3 end-user subjects, 1,680 trials) on 1 and 2 threads, and what one trial costs (building
// its simulation, references planned, versus running it).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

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
  for (auto _ : state) {
    std::filesystem::remove(db_path);
    auto db = ts::ResultsDatabase::open(db_path);
    ts::StudyOptions options;
    options.threads = static_cast<std::size_t>(state.range(0));
    options.progress = nullptr;
    const auto start = std::chrono::steady_clock::now();
    const auto report = ts::run_study(plan, db, options);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    trials += static_cast<double>(report.ran);
  }
  std::filesystem::remove(db_path);
  state.counters["trials"] = static_cast<double>(plan.trials.size());
  state.counters["trials_per_s"] = benchmark::Counter(trials, benchmark::Counter::kIsRate);
}
// (threads, subjects per cell; 0 = the file's 12 + 12 + 3 + 3)
BENCHMARK(BM_StudyFull)
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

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
