#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "telos/models/inference/step_features.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_tables.hpp"
#include "telos/scenarios/sweep_progress.hpp"

namespace telos::scenarios {

/// One trial with what RBII-2 saw at each of its inference steps, for β fitting offline.
struct CapturedTrial {
  TrialResult result;
  std::vector<models::StepFeatures> features;  ///< one per inference step
  std::vector<std::size_t> labels;             ///< the true goal y_t of each step
};

/// Runs one whole trial of `sim` seeded with `seed` (exactly as `Simulation::run`) and keeps each
/// inference step's features and label.
[[nodiscard]] CapturedTrial run_captured(const Simulation& sim, std::uint64_t seed);

/// Runs subject `subject`'s training trials of `plan` and fits its β* (and every other parameter
/// of `spec.training.fit`) on their logs alone, drawing from a stream derived from (study seed,
/// subject id): nothing of another subject enters it. β alone: `fit_beta_annealing` over
/// `spec.training.annealing`; several parameters: `models::fit_parameter_values` (a coarse grid,
/// then annealing) over all of the subject's training logs. @pre subject < plan.subjects.size().
[[nodiscard]] SubjectFit fit_subject(const StudyPlan& plan, std::size_t subject);

/// How to run a study.
struct StudyOptions {
  std::size_t threads = 0;          ///< worker threads; 0 = hardware concurrency
  std::string version = "unknown";  ///< recorded in a new database's `sweep` row
  std::FILE* progress = stderr;     ///< where progress goes; nullptr: quiet
  /// kBar: the sweep's bar (trials done / total, rate, ETA); kLines: one line per trained and
  /// per finished subject; kAutomatic: a bar on a terminal, else lines; kNone: quiet.
  ProgressStyle progress_style = ProgressStyle::kLines;
};

/// What a study run did.
struct StudyReport {
  std::string id;                ///< the study's sweep id
  std::size_t subjects = 0;      ///< subjects in the study
  std::size_t total = 0;         ///< trials in the study (training included)
  std::size_t ran = 0;           ///< trials run by this invocation (training is always rerun)
  std::size_t already_done = 0;  ///< subjects whose stages were stored before this run
  double seconds = 0.0;          ///< wall time of the run (not part of any result)
  /// A `StopSignal` asked to stop (core/stop_signal.hpp): the subjects whose stages had started were
  /// finished and stored, the others were not run (the next run resumes them).
  bool interrupted = false;
};

/// Runs `plan` into `db` (docs/study.md): first every subject's training trials, on the thread
/// pool, and its fit on its own training logs only (`fit_subject`); then each subject's stages
/// one and two with RBII-2 at its fitted values, and its row of the cross matrix (its stage-one
/// log-loss under every subject's fitted values).
/// Results are keyed, and written by the calling thread subject by subject in plan order, so
/// the database does not depend on the thread count. A database that already holds this study
/// is resumed: training is rerun (its fits must equal the stored ones) and subjects whose
/// stages are stored are skipped. Throws `telos::InputError` when `db` holds another sweep or
/// study, or a scenario override is rejected.
StudyReport run_study(const StudyPlan& plan, ResultsDatabase& db, const StudyOptions& options = {});

}  // namespace telos::scenarios
