#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/trial_summary.hpp"

namespace telos::scenarios {

/// What `telos infer` runs: a goal file (with `--set` values and fitted parameters) and a log.
struct LogInferenceRequest {
  std::filesystem::path goals_file;
  std::filesystem::path log_file;
  std::vector<std::string> overrides;          ///< "key.path=value", as `--set` gives them
  std::filesystem::path params;                ///< a fit file (`telos fit --out`); empty: none
  std::vector<models::ColumnMapping> columns;  ///< `--columns`: log column ← file column
  /// `--interface`: the interface the session was recorded with, for the summary (a log does
  /// not say); nothing: `null`.
  std::optional<models::InterfaceKind> interface;
};

/// The estimator bank run over a log: one inference step per log row.
struct LogInference {
  GoalFile goal_file;  ///< the goals and the inference configuration used
  models::TeleopLog log;
  /// Each step's beliefs: `t,estimator,map,confidence,p_<goal>…,beta_mean`, one row per step and
  /// estimator; `beta_mean` (rbii-2-adaptive's posterior mean of β) is empty on the other rows.
  std::string beliefs_csv;
  /// Every metric per estimator (docs/model.md) against the log's `goal` column; empty without it.
  std::array<std::optional<models::EstimatorMetrics>, models::kEstimatorCount> metrics;
  /// The log's true goal from its first row, then at each row where it changes.
  std::vector<IntentSpan> intent;
};

/// Loads the goal file and the log and runs the bank over it (`write_beliefs`: fill
/// `beliefs_csv`). Throws `telos::InputError` for any bad input (file:line:column and what was
/// expected).
[[nodiscard]] LogInference infer_log(const LogInferenceRequest& request, bool write_beliefs);

/// The summary of an inference, in the layout of `summary_json`: keys `version`, `status`
/// ("labelled" or "unlabelled"), `interface` (the request's, else null) and `assistance` (null:
/// a log does not say),
/// `metrics` (per estimator as in a trial's summary, then `task.intent_changes`; empty without
/// labels), `provenance` (`provenance_json` with the log's intent), and `infer` (what only an
/// inference knows: goals_file, log_file, log_format, inference_period, params, steps,
/// labelled, goals, inference).
[[nodiscard]] std::string infer_summary_json(const LogInferenceRequest& request,
                                             const LogInference& inference,
                                             const SummaryProvenance& provenance,
                                             const std::string& version);

/// A table for a terminal: one line per estimator with its percentages and log-loss.
[[nodiscard]] std::string infer_table(const LogInference& inference);

}  // namespace telos::scenarios
