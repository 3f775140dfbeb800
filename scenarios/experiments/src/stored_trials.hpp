// What both sweep drivers (threads: sweep_runner.cpp, MPI ranks: sweep_mpi.cpp) do with a batch
// of finished trials around storing it (private to telos::scenarios_experiments).
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/sweep_grid.hpp"
#include "telos/scenarios/sweep_progress.hpp"
#include "telos/scenarios/sweep_report.hpp"
#include "telos/scenarios/trial_runner.hpp"

namespace telos::scenarios {

/// Runs the trial `record` names (its cell and seed set) with the cell's overrides, as both
/// drivers do: its status and metrics go into `record`; a runner that throws anything but a
/// `telos::InputError` gives `TrialStatus::error(<what>)` (stored as "error: <what>") and no metrics. A thrown InputError (the
/// runner rejects the cell's overrides) is returned instead, naming the cell, and `record` is
/// left without a status.
inline std::optional<InputError> run_trial_into(const TrialRunner& runner,
                                                const std::vector<std::vector<Override>>& cells,
                                                TrialRecord& record) {
  try {
    auto outcome = runner.run(cells[record.cell], record.seed);
    record.status = std::move(outcome.status);
    record.metrics = std::move(outcome.metrics);
  } catch (const InputError& e) {
    return InputError(e.where(),
                      e.message() + " (" + describe_cell(record.cell, cells[record.cell]) + ")");
  } catch (const std::exception& e) {
    record.status = TrialStatus::error(e.what());
    record.metrics.clear();
  } catch (...) {
    record.status = TrialStatus::error("unknown exception");
    record.metrics.clear();
  }
  return std::nullopt;
}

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
    if (r.status.kind == TrialStatus::Kind::kError) ++report.errored;
    if (--missing[r.cell] == 0) progress.cell_finished(r.cell, cells.size(), cells[r.cell]);
  }
}

}  // namespace telos::scenarios
