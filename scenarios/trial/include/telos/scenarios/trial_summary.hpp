#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "telos/core/output_set.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// A span of the operator's intent: the goal called `goal` is wanted from `time_s` on (s).
struct IntentSpan {
  std::string goal;
  double time_s = 0.0;
};

/// What a summary records beyond the scenario's hash, so that a reader sees how it was made.
struct SummaryProvenance {
  std::vector<std::string> command;  ///< the command line, one argument per entry
  std::vector<Override> overrides;   ///< the `--set` values, in the order given
  std::vector<IntentSpan> intent;    ///< the operator's goal from the start, then each change
};

/// The intent spans of a trial: the goals of `result.intent` by name, at tick × dt.
[[nodiscard]] std::vector<IntentSpan> trial_intent(const Scenario& scenario,
                                                   const TrialResult& result);

/// The `provenance` object of every summary, keys in this order: `command` (the arguments),
/// `set` (each `--set` key and value, in the order given), `intent` (`goal`: the first goal;
/// `changed`: whether it changed; `changes`: each change's `time_s` and `goal`).
[[nodiscard]] nlohmann::ordered_json provenance_json(const SummaryProvenance& provenance);

/// The `summary.json` of one trial, keys in this order: scenario, source, scenario_hash, seed,
/// version, status, interface, assistance, metrics (as `TrialResult::metric_list`: per
/// estimator, its fields in `EstimatorMetrics::fields` order with the progress curves from
/// `_at_10` to `_at_100`; then `task.*`), provenance (`provenance_json`, with `provenance`'s
/// command and `--set` values and the trial's intent). Numbers are written shortest-round-trip,
/// so the same trial and command give the same bytes.
[[nodiscard]] std::string summary_json(const Scenario& scenario, const TrialResult& result,
                                       const std::string& version,
                                       const SummaryProvenance& provenance = {});

/// A short table of the trial for a terminal: one row per estimator, then the task metrics.
[[nodiscard]] std::string summary_table(const Scenario& scenario, const TrialResult& result);

/// The one atomic file writer (`telos/core/output_set.hpp`), for the callers in this namespace.
using telos::write_file_atomically;

}  // namespace telos::scenarios
