#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>

#include "telos/scenarios/mpi_launch.hpp"
#include "telos/scenarios/sweep_runner.hpp"

namespace telos::scenarios {

/// True when telos was built with MPI (CMake found `MPI::MPI_CXX`); otherwise `MpiSession`
/// and `run_sweep_mpi` throw.
[[nodiscard]] bool mpi_built();

/// MPI for one process: `MPI_Init_thread` (funnelled: only the constructing thread calls MPI) on
/// construction, `MPI_Finalize` on destruction. One per process.
class MpiSession {
 public:
  /// Initialises MPI. Throws `std::runtime_error` when telos was built without MPI.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// This process's rank in MPI_COMM_WORLD (0: the coordinator).
  [[nodiscard]] int rank() const { return rank_; }
  /// The number of ranks in MPI_COMM_WORLD.
  [[nodiscard]] int size() const { return size_; }

  /// Waits until every rank has called `meet` (a non-blocking barrier polled every
  /// millisecond) or `timeout` has passed; returns whether all ranks met. Used when every rank
  /// fails on the same command line: rank 0 reports and then meets the workers, so no worker
  /// exits (which makes mpirun kill the job) before rank 0's line is written. A rank that fails
  /// alone sees the timeout and reports for itself.
  [[nodiscard]] bool meet(std::chrono::milliseconds timeout) const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

/// `run_sweep` over MPI ranks, called by every rank with the same arguments. Rank 0 opens the
/// database at `db_path` (only rank 0 touches it), checks it holds this sweep (or records it),
/// and hands out the trials not yet stored (of `options.shard`) dynamically, in (cell, trial)
/// order, in chunks of `options.mpi_chunk` trials to whichever worker asks next; it stores each
/// returned chunk in one transaction and shows progress. Ranks 1…N−1 run the trials with
/// `options.threads` threads each (0 means 1) and send the records back as bytes. The stored
/// rows equal those of `run_sweep` on one process, whatever N; a job killed mid-way leaves the
/// committed chunks, and the next run (MPI or not) runs only the rest.
/// Returns the report on rank 0 and `std::nullopt` on the workers. Throws on rank 0 what
/// `run_sweep` throws (a database of another sweep before any trial runs; a rejected cell after
/// the workers stopped). Aborts the MPI job (`MPI_Abort`) when a worker's sweep id differs from
/// rank 0's (ranks started with different arguments), or when any other exception would leave
/// ranks waiting for each other (a database write error is rethrown after the workers stop).
/// @pre session.size() >= 2, spec.trials >= 1 and spec.scenario_hash == runner.scenario_hash().
std::optional<SweepReport> run_sweep_mpi(const MpiSession& session, const TrialRunner& runner,
                                         const SweepSpec& spec,
                                         const std::filesystem::path& db_path,
                                         const SweepOptions& options = {});

}  // namespace telos::scenarios
