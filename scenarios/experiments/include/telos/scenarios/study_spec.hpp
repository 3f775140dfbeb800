#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/random_stream.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/scenarios/study_robustness.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// How one operator parameter varies between the simulated subjects of a group.
struct ParamDistribution {
  enum class Kind : std::uint8_t { kFixed, kUniform, kNormal, kLogNormal };
  Kind kind = Kind::kFixed;
  double a = 0.0;  ///< the fixed value; uniform low; normal mean; log-normal median
  double b = 0.0;  ///< uniform high; normal s.d.; log-normal s.d. of the natural log
  double min = -std::numeric_limits<double>::infinity();  ///< draws are clipped to [min, max]
  double max = std::numeric_limits<double>::infinity();

  /// One draw, clipped to [min, max]. Uses exactly one stream value for every kind but fixed
  /// (none) and normal / log-normal (the stream's own normal draw).
  [[nodiscard]] double draw(RandomStream& rng) const;
};

/// One drawn operator parameter (`operator.params.<key>`) of a group.
struct StudyParam {
  std::string key;  ///< an `OperatorParams` key, e.g. "beta_true"
  ParamDistribution distribution;
};

/// A group of subjects (the paper's subjects without motor impairment, or its end users).
struct StudyGroup {
  std::string name;     ///< e.g. "novice", "end-user"
  std::string profile;  ///< the operator profile the subjects start from
  /// The subjects' operator model (`operator.model`: boltzmann, submovement or correlated);
  /// empty: the scenario files' own. `population.model` replaces it in every group.
  std::string model;
  std::vector<std::size_t> counts;  ///< subjects per interface, in `StudySpec::interfaces` order
  std::vector<StudyParam> params;   ///< drawn per subject, in file order
};

/// A task of stages one and two: one trial per goal plus one change-of-intent trial.
struct StudyTask {
  std::string name;      ///< e.g. "task1"
  std::string scenario;  ///< file name relative to the study file; `{interface}` is replaced
};

/// The training task whose logs fit each subject's β* and any other parameter named in
/// `fit` (paper §5.4).
struct StudyTraining {
  std::string scenario = "training-{interface}.yaml";  ///< as `StudyTask::scenario`
  std::size_t repetitions = 2;                         ///< trials per goal, >= 1
  models::AnnealingOptions annealing;                  ///< the β search (range [0, 20])
  /// The RBII-2 parameters fitted per subject (`training.fit`, keys below `inference.` that
  /// `models::fit_parameters()` lists), in file order; "beta" is always among them. Exactly
  /// {"beta"}: the one-parameter search of `annealing`; more: `models::fit_parameter_values`.
  std::vector<std::string> fit = {"beta"};

  /// True when only β is fitted (the default).
  [[nodiscard]] bool fits_beta_only() const { return fit.size() == 1 && fit.front() == "beta"; }
};

/// A study file (docs/study.md): the population, the training task and the tasks of the
/// two stages. A plain value.
struct StudySpec {
  std::string name;                     ///< `name`, or the file's stem
  std::string source;                   ///< the file it was read from
  std::filesystem::path directory;      ///< where scenario file names are resolved
  std::uint64_t seed = 1;               ///< the study seed; every subject and trial derives from it
  std::vector<std::string> interfaces;  ///< "joystick" and/or "sip-n-puff", between subjects
  std::vector<StudyGroup> groups;
  StudyTraining training;
  std::vector<StudyTask> tasks;
  /// The estimators that drive assistance in stage two, in order ("rbii-1", "rbii-2").
  std::vector<std::string> assisted = {"rbii-1", "rbii-2"};
  /// FNV-1a of the file's content after the overrides, 16 hex digits.
  std::string content_hash;
  /// Scenario keys set on every trial (a robustness run's setting, e.g. `inference.kappa`);
  /// empty for the study file itself.
  std::vector<Override> settings;
  /// The settings the report checks every claim against (`robustness:`, docs/study.md).
  StudyRobustness robustness;

  /// The scenario file `pattern` names for `interface`, resolved against `directory`.
  [[nodiscard]] std::filesystem::path scenario_path(const std::string& pattern,
                                                    const std::string& interface) const;
  /// `pattern` with `{interface}` replaced (the name the database records).
  [[nodiscard]] static std::string scenario_name(const std::string& pattern,
                                                 const std::string& interface);
};

/// Command-line changes of a study file (`telos study --seed --subjects --tasks`).
struct StudyOverrides {
  std::optional<std::uint64_t> seed;
  std::optional<std::size_t> subjects_per_cell;  ///< every (group, interface) gets this many
  std::optional<std::size_t> tasks;              ///< keep the first N tasks, N >= 1
};

/// True when the YAML file at `path` is a study file rather than a scenario (a map with
/// `groups` and `tasks`). Throws `telos::InputError` when it cannot be read or parsed.
[[nodiscard]] bool is_study_file(const std::filesystem::path& path);

/// Reads and checks the study file at `path` and applies `overrides`. Every problem throws
/// `telos::InputError` as `file:line:column: key.path: what was expected` (an unknown key, a
/// bad distribution, an unknown interface, profile or estimator, a count of zero subjects).
/// The scenario files it names are not read here.
[[nodiscard]] StudySpec load_study(const std::filesystem::path& path,
                                   const StudyOverrides& overrides = {});

/// True when a parsed document is a study rather than a scenario (a map with `groups` and
/// `tasks`).
[[nodiscard]] bool is_study(const YamlNode& root);

/// As `load_study`, from the parsed document of the study file at `path` (read once by the
/// caller).
[[nodiscard]] StudySpec read_study(const YamlNode& root, const std::filesystem::path& path,
                                   const StudyOverrides& overrides = {});

}  // namespace telos::scenarios
