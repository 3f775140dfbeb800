#pragma once

#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "telos/scenarios/results_database.hpp"

namespace telos::scenarios {

/// A metric's mean over one cell's trials with a 95 % Student-t interval.
struct MetricSummary {
  std::string name;
  std::size_t count = 0;    ///< trials with a finite value (NaN / NULL are left out)
  double mean = 0.0;        ///< NaN when count = 0
  double sd = 0.0;          ///< sample standard deviation (n − 1); NaN when count < 2
  double half_width = 0.0;  ///< t_{0.975, n−1} · sd / √n; NaN when count < 2
};

/// One cell's summary.
struct CellSummary {
  std::size_t cell = 0;
  std::vector<Override> values;  ///< the cell's overrides, in axis order
  std::size_t trials = 0;        ///< stored trials of the cell
  std::vector<std::pair<std::string, std::size_t>> statuses;  ///< (status, count), by status
  std::vector<MetricSummary> metrics;  ///< in order of first appearance in the trials
};

/// A whole database's summary.
struct SweepSummary {
  StoredSweep sweep;
  std::vector<CellSummary> cells;  ///< every cell, in cell order (also cells without trials)
};

/// The 0.975 quantile of Student's t distribution with `dof` degrees of freedom (the factor of a
/// two-sided 95 % interval), computed by bisection on the regularised incomplete beta function;
/// accurate to 1e-9. @pre dof >= 1.
[[nodiscard]] double student_t_975(std::size_t dof);

/// Mean, standard deviation and 95 % half-width of `values` (non-finite values are left out).
[[nodiscard]] MetricSummary summarize_values(std::string name, const std::vector<double>& values);

/// Summarises every cell of `db`. Throws `telos::InputError` when it holds no sweep.
[[nodiscard]] SweepSummary summarize(const ResultsDatabase& db);

/// The metrics `telos sweep --summary` prints unless told otherwise: per estimator %
/// correct-confident and log-loss, and the task's completion, time and mode switches.
[[nodiscard]] std::vector<std::string> default_summary_metrics();

/// Keeps, in every cell, only the metrics `names` selects, in the order of `names`: a name is a
/// metric ("rbii-2.log_loss"), a prefix ending in '*' ("rbii-2.*"), or "all" (every metric).
/// Names that match nothing throw `telos::InputError` naming `source` and the stored metrics,
/// unless `skip_missing` (for the default list, which a database may lack parts of).
[[nodiscard]] SweepSummary select_metrics(SweepSummary summary,
                                          const std::vector<std::string>& names,
                                          std::string_view source, bool skip_missing = false);

/// The number of cells with at least one stored trial.
[[nodiscard]] std::size_t stored_cell_count(const SweepSummary& summary);

/// Prints `summary` as aligned text: a header naming the sweep, then one row per (cell, metric)
/// with the cell's values, n, mean and the 95 % interval, then each cell's status counts. Cells
/// without a stored trial are left out; the header counts the cells stored, and the grid's size
/// when it is larger.
void print_summary_table(std::ostream& out, const SweepSummary& summary);
/// Writes `summary` as CSV: `cell,<key>…,metric,n,mean,sd,ci95_low,ci95_high` (empty fields for
/// NaN), one row per (cell, metric).
void write_summary_csv(std::ostream& out, const SweepSummary& summary);

}  // namespace telos::scenarios
