#pragma once

#include <filesystem>
#include <string>

#include "telos/scenarios/simulation.hpp"

namespace telos::scenarios {

/// The `summary.json` of one trial: scenario, seed, hash, version, status, every metric per
/// estimator and the task metrics. Keys are sorted and numbers written shortest-round-trip, so
/// the same trial gives the same bytes.
[[nodiscard]] std::string summary_json(const Scenario& scenario, const TrialResult& result,
                                       const std::string& version);

/// A short table of the trial for a terminal: one row per estimator, then the task metrics.
[[nodiscard]] std::string summary_table(const Scenario& scenario, const TrialResult& result);

/// Writes `text` to `path` through a temporary file renamed into place, so a reader never sees a
/// half-written file. Throws `telos::InputError` when it cannot.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace telos::scenarios
