#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/shared_cache.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/scenario_file.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/subject_population.hpp"
#include "telos/scenarios/sweep_spec.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// The scenario files a study reads, each read and parsed once, by path; thread-safe.
using ScenarioFiles = SharedCache<ScenarioFile>;

/// `load_scenario(path, overrides)`, with the file read and parsed once per `files`. Throws
/// `telos::InputError` as `load_scenario` does (a file that does not load is read again at its
/// next use, and fails again).
[[nodiscard]] Scenario load_study_scenario(ScenarioFiles& files, const std::filesystem::path& path,
                                           const std::vector<Override>& overrides = {});

/// The values fitted to a subject besides β* (`training.fit`), by key below `inference.`.
using FittedValues = std::map<std::string, double>;

/// The stage of a study trial.
enum class StudyStage : std::uint8_t {
  kTraining,  ///< the training task, teleoperation; its logs fit the subject's β*
  kTeleop,    ///< stage one: teleoperation without assistance, all four estimators online
  kAssisted,  ///< stage two: the same trials, one estimator driving blended assistance
};

/// One trial of a study: one cell of its database, with one trial.
struct StudyTrial {
  std::size_t subject = 0;  ///< index into `StudyPlan::subjects`
  StudyStage stage = StudyStage::kTeleop;
  std::string assistance = "none";  ///< "none" or the assisting estimator (stage two)
  std::optional<std::size_t> task;  ///< index into `StudySpec::tasks`; none for training
  std::string task_name;            ///< the task's name, or "training"
  std::string scenario;             ///< the scenario's file name, relative to the study file
  std::optional<std::string> goal;  ///< the intended goal; none: a change-of-intent trial
  std::size_t repetition = 0;       ///< training: which repetition of the goal
  /// The trial's seed: a function of (study seed, subject id, task, goal or change, repetition)
  /// only, so the teleoperated and both assisted runs of a trial share it (paired trials) and
  /// no other subject or count changes it. 63 bits.
  std::uint64_t seed = 0;

  [[nodiscard]] bool change_of_intent() const { return !goal.has_value(); }
  /// The stage's name in the database: "training", "teleop", or the assisting estimator.
  [[nodiscard]] std::string stage_name() const;
};

/// Everything a study will run, fixed before anything runs: the subjects and every trial in
/// cell order (per subject: training, then stage one, then stage two per assisting estimator;
/// within a stage task by task, each goal in scenario order, then the change-of-intent trial).
struct StudyPlan {
  StudySpec spec;
  std::vector<Subject> subjects;
  std::vector<StudyTrial> trials;
  /// Per subject, its trials' indices (cells), training first.
  std::vector<std::vector<std::size_t>> training_trials;
  std::vector<std::vector<std::size_t>> test_trials;  ///< stages one and two
  /// The goal names of the training scenario and of every task, per interface:
  /// `goal_names[interface][0]` training, `[interface][1 + task]` the tasks.
  std::vector<std::vector<std::vector<std::string>>> goal_names;
  /// What identifies the study in its database: the study file's hash combined with every
  /// scenario's content hash, a grid of the design keys (subject, group, interface, stage,
  /// task, scenario, assistance, goal, change of intent, repetition) and the seed.
  SweepSpec sweep;
  /// The scenario files the plan and its runs read, each once; shared by the plans of the
  /// study's robustness runs (`plan_study`'s `files`).
  std::shared_ptr<ScenarioFiles> files = std::make_shared<ScenarioFiles>();

  /// The overrides cell `trial` records and runs with: the design keys, then the subject's
  /// operator keys, then (except for training) `inference.beta` = the subject's β* and
  /// `inference.<key>` = each other fitted value of `fitted`, in `training.fit` order. Keys
  /// whose scenario meaning is nil are left out (`operator.goal` of a change-of-intent trial).
  [[nodiscard]] std::vector<Override> cell(std::size_t trial, std::optional<double> beta_star,
                                           const FittedValues& fitted = {}) const;
  /// The scenario overrides of cell `trial` (the cell's keys that are scenario keys).
  [[nodiscard]] std::vector<Override> scenario_overrides(std::size_t trial,
                                                         std::optional<double> beta_star,
                                                         const FittedValues& fitted = {}) const;
  /// The scenario of cell `trial`: its file with `scenario_overrides(trial, beta_star, fitted)`.
  [[nodiscard]] Scenario scenario(std::size_t trial, std::optional<double> beta_star,
                                  const FittedValues& fitted = {}) const;
};

/// Draws the population and lists every trial of `spec`, reading each scenario file it names
/// (goal names and content hashes; nothing is planned). Throws `telos::InputError` for a
/// scenario file that does not load, or one whose interface is not the one it is listed for.
/// The plan reads its scenario files through `files` (a new set when null).
[[nodiscard]] StudyPlan plan_study(const StudySpec& spec,
                                   std::shared_ptr<ScenarioFiles> files = nullptr);

}  // namespace telos::scenarios
