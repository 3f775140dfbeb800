// What both sweep drivers (threads: sweep_runner.cpp, MPI ranks: sweep_mpi.cpp) do with a batch
// of finished trials around storing it (private to telos::scenarios_experiments).
#pragma once

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/sweep_grid.hpp"
#include "telos/scenarios/sweep_progress.hpp"
#include "telos/scenarios/sweep_report.hpp"

namespace telos::scenarios {

/// Puts a batch in (cell, trial) order, so that even the database file's insertion history does
/// not depend on which worker finished first.
inline void sort_trials(std::vector<TrialRecord>& batch) {
  std::sort(batch.begin(), batch.end(), [](const TrialRecord& a, const TrialRecord& b) {
    return std::pair(a.cell, a.trial) < std::pair(b.cell, b.trial);
  });
}

/// Checks that what `db` stores fits a sweep of `cell_count` cells × `trials` trials per cell
/// before a resume or a merge trusts it: every trial row lies inside the sweep, every metric row
/// belongs to a stored trial, and every trial that did not end in an error ("error: …") has
/// metric rows. Throws `telos::InputError` naming the file and the first rows that do not fit
/// ("the database does not match its sweep"). Reads the tables once, holding a count per trial.
void check_stored_trials(const ResultsDatabase& db, std::size_t cell_count, std::size_t trials);

/// Counts a batch once it is committed: the report's transactions, trials run and errors, the
/// progress display, and each cell whose last missing trial it holds. @pre every r.cell <
/// missing.size() == cells.size().
inline void count_stored_trials(const std::vector<TrialRecord>& batch, SweepReport& report,
                                SweepProgress& progress, std::vector<std::size_t>& missing,
                                const std::vector<std::vector<Override>>& cells) {
  ++report.transactions;
  report.ran += batch.size();
  progress.trials_stored(batch.size());
  for (const auto& r : batch) {
    if (r.status.rfind("error: ", 0) == 0) ++report.errored;
    if (--missing[r.cell] == 0) progress.cell_finished(r.cell, cells.size(), cells[r.cell]);
  }
}

}  // namespace telos::scenarios
