// A sweep of the toy trial, as a separate process: the kill-and-resume test runs it, kills it
// with SIGKILL mid-run and runs it again; the plot test uses it to make a fixture database.
//   sweep_toy_tool --db FILE [--trials N] [--threads T] [--seed S] [--delay-us D] [--paper]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "scenarios/sweep/toy_trial_runner.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/sweep_runner.hpp"

int main(int argc, char** argv) {
  using namespace telos::scenarios;
  std::string db_path;
  testing::ToyOptions toy;
  SweepSpec spec;
  spec.trials = 10;
  SweepOptions options;
  options.threads = 2;
  options.progress_stream = nullptr;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const char* next = i + 1 < argc ? argv[i + 1] : "";
    if (arg == "--db") {
      db_path = next;
      ++i;
    } else if (arg == "--trials") {
      spec.trials = std::strtoull(next, nullptr, 10);
      ++i;
    } else if (arg == "--threads") {
      options.threads = std::strtoull(next, nullptr, 10);
      ++i;
    } else if (arg == "--seed") {
      spec.seed = std::strtoull(next, nullptr, 10);
      ++i;
    } else if (arg == "--delay-us") {
      toy.delay = std::chrono::microseconds(std::strtoll(next, nullptr, 10));
      ++i;
    } else if (arg == "--paper") {
      toy.paper_metrics = true;
    } else {
      std::fprintf(stderr, "sweep_toy_tool: unknown argument '%s'\n", arg.c_str());
      return 2;
    }
  }
  if (db_path.empty() || spec.trials < 1) {
    std::fprintf(stderr, "sweep_toy_tool: needs --db FILE and --trials >= 1\n");
    return 2;
  }
  try {
    if (toy.paper_metrics) {
      spec.grid.add_axis(parse_grid_axis("inference.delta=0:0.5:3"));
      spec.grid.add_axis(parse_grid_axis("inference.beta=0:10:3"));
      spec.grid.add_axis(parse_grid_axis("assistance.estimator=none,rbii-1,rbii-2"));
    } else {
      spec.grid.add_axis(parse_grid_axis("a=0:1:4"));
      spec.grid.add_axis(parse_grid_axis("b=1,2,3"));
    }
    const testing::ToyTrialRunner runner(toy);
    spec.scenario_hash = runner.scenario_hash();
    auto db = ResultsDatabase::open(db_path);
    const auto report = run_sweep(runner, spec, db, options);
    std::printf("%zu of %zu trials ran (%zu stored before)\n", report.ran, report.total,
                report.already_done);
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "sweep_toy_tool: %s\n", e.what());
    return 2;
  }
  return 0;
}
