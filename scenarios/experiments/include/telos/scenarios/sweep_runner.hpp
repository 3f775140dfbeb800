#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/sweep_progress.hpp"
#include "telos/scenarios/sweep_report.hpp"
#include "telos/scenarios/sweep_shard.hpp"
#include "telos/scenarios/sweep_spec.hpp"
#include "telos/scenarios/trial_runner.hpp"

namespace telos::scenarios {

/// How to run a sweep.
struct SweepOptions {
  std::size_t threads = 0;          ///< worker threads; 0 = hardware concurrency
  std::string version = "unknown";  ///< recorded in a new database's `sweep` row
  std::FILE* progress_stream = stderr;
  ProgressStyle progress_style = ProgressStyle::kAutomatic;
  /// Most trials per transaction. Finished trials are committed as soon as the writer is free,
  /// so a batch holds whatever finished meanwhile, up to this many.
  std::size_t max_batch = 256;
  /// Runs only this slice of the (cell, trial) list (see `SweepShard`); the database records
  /// the same sweep as a whole run, so shards can be merged (`merge_databases`).
  SweepShard shard{};
  /// Under MPI (`run_sweep_mpi`): trials per assignment to a worker rank; 0 means four per
  /// worker thread.
  std::size_t mpi_chunk = 0;
};

/// Runs every trial of `spec` not yet stored in `db` on a thread pool and stores each, keyed
/// by (cell, trial), with seed `trial_seed(spec.seed, cell, trial)`. Trials are queued in
/// (cell, trial) order (only those of `options.shard`); results are written by the calling thread
/// in transactions, so the stored rows do not depend on the thread count or timing. A trial whose
/// runner throws a `std::exception` other than `telos::InputError` is stored with status "error:
/// <what>" and no metrics. Throws `telos::InputError` when `db` holds a different sweep, or (after
/// storing what finished) when the runner rejects a cell's overrides. Once
/// `StopSignal::requested()` (core/stop_signal.hpp), no further trial starts: the running ones are
/// finished and stored and the report says `interrupted`.
/// @pre spec.trials >= 1 and spec.scenario_hash == runner.scenario_hash().
SweepReport run_sweep(const TrialRunner& runner, const SweepSpec& spec, ResultsDatabase& db,
                      const SweepOptions& options = {});

}  // namespace telos::scenarios
