#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// A value of a stored study trial that a `--set` of a what-if re-run replaced.
struct ReplacedValue {
  std::string key;     ///< the scenario key, e.g. "operator.params.magnitude_noise_sd"
  std::string stored;  ///< the trial's own value (drawn for its subject, or of its design)
  std::string given;   ///< the `--set` value the what-if ran with instead
};

/// A trace and the scenario that made it, ready to replay.
struct ReplaySource {
  std::filesystem::path trace;  ///< the trace.csv
  Scenario scenario;            ///< loaded with the trial's overrides
  std::string title;            ///< what the page's title says
  /// A what-if re-run of a stored study trial: the `--set` values it ran with on top of the
  /// trial's own (the trace is not the stored trial's).
  std::vector<Override> what_if;
  /// The trial's own values among them: each stored key a `--set` replaced, in `--set` order.
  std::vector<ReplacedValue> replaced;
};

/// The scenario of the trace at `trace`: `scenario_path` when given, else the `source` that
/// `summary.json` beside the trace names; loaded with `overrides` (the run's `--set` values).
/// When the summary exists its `scenario_hash` must equal the loaded scenario's. Throws
/// `telos::InputError` when there is neither a summary nor a scenario path, the summary cannot
/// be read, or the hashes differ (naming both and the file).
[[nodiscard]] ReplaySource locate_replay(const std::filesystem::path& trace,
                                         const std::optional<std::filesystem::path>& scenario_path,
                                         const std::vector<Override>& overrides);

/// Which stored trial to run again.
struct StoredTrialRequest {
  std::filesystem::path db;  ///< a sweep's or a study's database
  std::size_t cell = 0;
  std::size_t trial = 0;
  /// A sweep's scenario file; for a study, the study file (or its folder): the trial's scenario
  /// is the cell's `study.scenario` beside it.
  std::filesystem::path scenario;
  /// A sweep's `--set` values (the cells' values go on top; the sweep's hash must match). For a
  /// study, which has none of its own, what-if values: they go on top of the cell's values.
  std::vector<Override> overrides;
  std::filesystem::path out;        ///< where trace.csv and summary.json are written
  std::string version;              ///< recorded in summary.json
};

/// Runs trial (`cell`, `trial`) of a database again with its stored seed and the cell's values
/// on top of the scenario, writing `out/trace.csv` and `out/summary.json`, and checks that it
/// ends as stored (status and every metric, bit for bit): a trial is a function of its
/// scenario, cell and seed. A study trial with `overrides` is a what-if: the stored trial is run
/// and checked first (so the scenario files are the study's), then the trial again with the
/// overrides on top of the cell's values (they win, also over values drawn for the subject),
/// which writes the trace and is not compared; `ReplaySource::replaced` lists the stored values
/// they replaced. Throws `telos::InputError` for an unknown cell or trial, a sweep whose
/// scenario hash is not the given file's (with the overrides), or a different outcome.
[[nodiscard]] ReplaySource rerun_stored_trial(const StoredTrialRequest& request);

}  // namespace telos::scenarios
