// `telos sweep`: Monte Carlo over a grid of scenario values (Δ × β × …), `--trials` seeds per
// cell, on a thread pool, into a resumable SQLite database; `--summary` prints per-cell means
// with 95 % intervals. See docs/sweep.md. `--shard K/N` runs one slice (joined by `telos
// merge`), and under `mpirun -np N` the trials are spread over the ranks (docs/distributed.md).
//
// This file builds twice: into `telos`, which links no MPI, so that a plain run, validate or
// sweep never loads Open MPI (TELOS_SWEEP_MPI_IN_PROCESS=0: under mpirun, the command continues
// in `telos-mpi-sweep`, which sits beside it), and into `telos-mpi-sweep`, the same command
// with the MPI backend linked in (TELOS_SWEEP_MPI_IN_PROCESS=1). The command is registered by
// register_sweep.cpp with the scenario files' trial runner; a test copy of the CLI registers it
// with a toy runner instead (add_sweep_command's factory).
#include "telos/command_sweep.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/child_process.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/plan_cache_option.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/core/stop_signal.hpp"
#include "telos/scenarios/sweep_mpi.hpp"
#include "telos/scenarios/sweep_progress.hpp"
#include "telos/scenarios/sweep_runner.hpp"
#include "telos/scenarios/sweep_summary.hpp"
#include "telos/scenarios/trial_runner.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

#ifndef TELOS_SWEEP_MPI_IN_PROCESS
#define TELOS_SWEEP_MPI_IN_PROCESS 0
#endif

namespace {

using telos::InputError;
namespace ts = telos::scenarios;

// Whether this program runs MPI sweeps itself. When not, nothing below names an MPI function
// outside a discarded `if constexpr` branch, so the program links without telos::sweep_mpi.
constexpr bool kMpiInProcess = TELOS_SWEEP_MPI_IN_PROCESS != 0;
constexpr const char* kNoMpi =
    "started by mpirun, but this telos was built without MPI (install libopenmpi-dev and "
    "reconfigure), or run it without mpirun";

struct SweepArgs {
  std::string scenario;
  std::optional<std::string> delta;  // given, even as '' (an error, not a dropped axis)
  std::optional<std::string> beta;
  std::vector<std::string> grid;
  std::vector<std::string> set;
  long long trials = 10;
  long long threads = 0;
  std::uint64_t seed = 1;
  std::string db;
  std::string progress = "auto";
  std::string summary;
  std::string summary_csv;
  std::vector<std::string> metrics;
  std::string shard;
  ts::TrialRunnerFactory make_runner;  // the runner of the scenario file
};

void print_summary(const SweepArgs& args) {
  if (!args.scenario.empty()) {
    throw InputError({"telos sweep"}, "give either SCENARIO or --summary FILE.db, not both");
  }
  auto summary = ts::summarize(ts::ResultsDatabase::open_existing(args.summary));
  // --metrics selects for the table and the CSV; without it the table shows the compact default
  // and the CSV every metric.
  if (!args.metrics.empty())
    summary = ts::select_metrics(std::move(summary), args.metrics, "--metrics");
  if (args.summary_csv == "-") {
    ts::write_summary_csv(std::cout, summary);
    return;
  }
  if (args.metrics.empty()) {
    ts::print_summary_table(
        std::cout, ts::select_metrics(summary, ts::default_summary_metrics(), "--metrics", true));
  } else {
    ts::print_summary_table(std::cout, summary);
  }
  if (!args.summary_csv.empty()) {
    std::ofstream out(args.summary_csv);
    if (!out) throw InputError({args.summary_csv}, "cannot open the file for writing");
    ts::write_summary_csv(out, summary);
  }
}

/// `*in_mpi_sweep` becomes true once the ranks run the sweep together (run_sweep_mpi).
void sweep(const SweepArgs& args, int* exit_code, const ts::MpiSession* mpi,
           bool* in_mpi_sweep = nullptr);
[[maybe_unused]] void hand_over_to_mpi_program();

void run(const SweepArgs& args, int* exit_code) {
  if (!ts::launched_by_mpirun()) {
    sweep(args, exit_code, nullptr);
    return;
  }
  if constexpr (!kMpiInProcess) {
    hand_over_to_mpi_program();
  } else {
    // Under mpirun every rank parses the same command; rank 0 reports errors, the others stay
    // quiet so that a bad argument prints one line, not one per rank.
    if (!ts::mpi_built()) throw InputError({"telos sweep"}, kNoMpi);
    const ts::MpiSession mpi;
    bool in_mpi_sweep = false;
    try {
      sweep(args, exit_code, &mpi, &in_mpi_sweep);
    } catch (const InputError& e) {
      // Inside the sweep only rank 0 throws, after telling the workers, which end quietly.
      if (in_mpi_sweep) throw;
      // Every rank fails alike on the same command line. Rank 0 writes its line before the ranks
      // meet: a worker exiting first would have mpirun kill rank 0 before it is written. A rank
      // that fails alone (a file missing on its node) meets no one and speaks for itself.
      if (mpi.rank() == 0) {
        std::fprintf(stderr, "telos: %s\n", e.what());
        std::fflush(stderr);
      }
      if (!mpi.meet(std::chrono::seconds(10)) && mpi.rank() != 0) {
        std::fprintf(stderr, "telos: MPI rank %d: %s\n", mpi.rank(), e.what());
      }
      *exit_code = 2;
    }
  }
}

// Every rank hands the same command line over before MPI is initialised; the program it becomes
// keeps this process (mpirun's child) and its environment. Returns only by throwing. (Unused in
// telos-mpi-sweep, where the call sits in a discarded branch.)
[[maybe_unused]] void hand_over_to_mpi_program() {
  const auto program = telos::cli::sibling_program("telos-mpi-sweep");
  if (!std::filesystem::exists(program)) throw InputError({"telos sweep"}, kNoMpi);
  auto argv = telos::cli::command_line();
  argv.front() = program.string();
  const auto why = telos::cli::exec_program(std::move(argv));
  throw InputError({program.string()}, "cannot start the MPI sweep program: " + why);
}

void sweep(const SweepArgs& args, int* exit_code, const ts::MpiSession* mpi, bool* in_mpi_sweep) {
  if (mpi != nullptr && mpi->rank() != 0 && !args.summary.empty()) return;
  if (!args.summary.empty()) {
    print_summary(args);
    return;
  }
  if (!args.summary_csv.empty()) {
    throw InputError({"--summary-csv"}, "needs --summary FILE.db");
  }
  if (!args.metrics.empty()) throw InputError({"--metrics"}, "needs --summary FILE.db");
  if (args.scenario.empty()) {
    throw InputError({"telos sweep"}, "expected a SCENARIO file (or --summary FILE.db)");
  }
  // Everything the command line alone can check is checked before the scenario is loaded.
  ts::SweepSpec spec;
  if (args.delta) {
    spec.grid.add_axis(ts::parse_grid_values("inference.delta", *args.delta, "--delta"), "--delta");
  }
  if (args.beta) {
    spec.grid.add_axis(ts::parse_grid_values("inference.beta", *args.beta, "--beta"), "--beta");
  }
  for (const auto& g : args.grid) spec.grid.add_axis(ts::parse_grid_axis(g, "--grid"), "--grid");
  if (args.trials < 1) {
    throw InputError({"--trials"},
                     "expected a whole number >= 1, got " + std::to_string(args.trials));
  }
  ts::check_sweep_size(spec.grid, static_cast<std::uint64_t>(args.trials), "--trials");
  if (args.threads < 0) {
    throw InputError({"--threads"},
                     "expected a whole number >= 0 (0: one per hardware "
                     "thread), got " +
                         std::to_string(args.threads));
  }
  ts::SweepOptions options;
  options.threads = static_cast<std::size_t>(args.threads);
  options.version = TELOS_VERSION;
  options.progress_style = ts::parse_progress_style(args.progress);
  if (!args.shard.empty()) options.shard = ts::parse_shard(args.shard, "--shard");
  const auto overrides = telos::cli::parse_set_options(args.set);

  const auto runner = args.make_runner(args.scenario, overrides);
  spec.scenario_hash = runner->scenario_hash();
  spec.trials = static_cast<std::size_t>(args.trials);
  spec.seed = args.seed;
  const std::string db_path =
      args.db.empty() ? std::filesystem::path(args.scenario).stem().string() + ".sweep.db"
                      : args.db;
  ts::SweepReport report;
  std::size_t stored = 0;
  std::string ranks;
  if (mpi != nullptr && mpi->size() > 1) {
    if constexpr (kMpiInProcess) {
      if (in_mpi_sweep != nullptr) *in_mpi_sweep = true;
      const auto result = ts::run_sweep_mpi(*mpi, *runner, spec, db_path, options);
      if (!result) return;  // a worker: rank 0 reports
      report = *result;
      stored = report.already_done + report.ran;
      ranks = " (" + std::to_string(mpi->size()) + " MPI ranks)";
    }
  } else {
    auto db = ts::ResultsDatabase::open(db_path);
    const telos::core::StopSignal stop_signal(telos::core::StopPolicy::kBatch);
    report = ts::run_sweep(*runner, spec, db, options);
    stored = db.trial_count();
  }
  if (options.shard.whole()) {
    std::printf("sweep %s: %zu trials run, %zu already stored, %zu of %zu in %s%s\n",
                report.id.c_str(), report.ran, report.already_done, stored, report.total,
                db_path.c_str(), ranks.c_str());
  } else {
    std::printf("sweep %s shard %zu/%zu: %zu trials run, %zu already stored, %zu of %zu in %s%s\n",
                report.id.c_str(), options.shard.index, options.shard.count, report.ran,
                report.already_done, report.already_done + report.ran, report.total,
                db_path.c_str(), ranks.c_str());
  }
  if (report.interrupted) {
    std::fprintf(stderr,
                 "telos sweep: interrupted by a signal; the trials stored are kept: run the same "
                 "command to resume\n");
    *exit_code = telos::core::StopSignal::requested() ? telos::core::StopSignal::exit_code() : 1;
    return;
  }
  if (report.errored > 0) {
    std::fprintf(stderr,
                 "telos sweep: %zu trials failed with an error (status 'error: …' in the trials "
                 "table)\n",
                 report.errored);
    *exit_code = 1;
  }
}

}  // namespace

namespace telos::cli {

void add_sweep_command(CLI::App& app, int* exit_code, ts::TrialRunnerFactory make_runner) {
  auto args = std::make_shared<SweepArgs>();
  args->make_runner = std::move(make_runner);
  auto* cmd = app.add_subcommand(
      "sweep", "Monte Carlo over a grid of scenario values into a resumable SQLite database");
  cmd->add_option("scenario", args->scenario, "scenario file (YAML)");
  cmd->add_option("--delta", args->delta,
                  "sweep inference.delta: a:b:n (n values, a to b) or v1,v2,…");
  cmd->add_option("--beta", args->beta, "sweep inference.beta: a:b:n or v1,v2,…");
  // Each --grid / --set takes one value, so the scenario may follow them.
  cmd->add_option("--grid", args->grid,
                  "sweep any key: key.path=a:b:n or key.path=v1,v2,… (repeatable)")
      ->allow_extra_args(false);
  cmd->add_option("--trials", args->trials, "seeds per cell (default 10)");
  cmd->add_option("--threads", args->threads,
                  "worker threads (default: one per hardware thread; under mpirun: per worker "
                  "rank, default 1)");
  cmd->add_option("--seed", args->seed, "sweep seed; every trial seed derives from it (default 1)")
      ->check(telos::cli::seed_check());
  cmd->add_option("--db", args->db, "results database (default: <scenario>.sweep.db)");
  telos::cli::add_set_option(cmd, &args->set);
  telos::cli::add_plan_cache_option(cmd);
  cmd->add_option("--progress", args->progress, "auto (bar on a terminal), bar, lines or none");
  cmd->add_option("--shard", args->shard,
                  "run only slice K of N (K/N, 1 <= K <= N): trial i of the sweep's (cell, trial) "
                  "list when i mod N = K-1; join the databases with telos merge");
  cmd->add_option("--summary", args->summary, "print per-cell means with 95% intervals of FILE.db");
  cmd->add_option("--summary-csv", args->summary_csv,
                  "with --summary: also write CSV here ('-': CSV to stdout only)");
  cmd->add_option("--metrics", args->metrics,
                  "with --summary: the metrics to show, comma-separated: names, prefixes ending "
                  "in '*', or 'all' (default: % correct-confident and log-loss per estimator, "
                  "task completion, time and mode switches)")
      ->delimiter(',')
      ->allow_extra_args(false);
  cmd->callback([args, exit_code] { run(*args, exit_code); });
}

}  // namespace telos::cli
