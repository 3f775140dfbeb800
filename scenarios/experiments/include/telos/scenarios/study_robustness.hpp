#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

struct StudySpec;
struct StudyPlan;
struct StudyOptions;

/// The profile a robustness run's subjects of one group start from (their drawn parameters
/// are applied on top of it, as in the study).
struct GroupProfile {
  std::string group;    ///< a group's name; empty: every group
  std::string profile;  ///< an operator profile (docs/operator.md), e.g. "calibrated-gamepad"
};

/// An operator model of the robustness table: a name, the model and profiles it gives the
/// subjects, and any further scenario keys. None of them for the study's own operators (the
/// first entry), which are not run again.
struct StudyOperatorModel {
  std::string name;                    ///< e.g. "calibrated-submovement"; names the column
  std::string model;                   ///< `operator.model` of every trial; empty: unchanged
  std::vector<GroupProfile> profiles;  ///< the groups' profiles replaced, in file order
  std::vector<Override> settings;      ///< scenario keys set on every trial of the model's run

  /// True when the entry changes nothing: the study's own operators.
  [[nodiscard]] bool is_own() const {
    return model.empty() && profiles.empty() && settings.empty();
  }
};

/// The `robustness:` section of a study file (docs/study.md): the settings every claim's
/// verdict is checked against. The study's own setting is always one of them.
struct StudyRobustness {
  std::vector<std::uint64_t> seeds;        ///< study seeds (the run's own seed is added)
  std::vector<double> memory_cost_scales;  ///< λ values (1/m), the memory estimator's cost scale
  std::vector<double> kappas;              ///< κ values (1/m), the proximity scale of RBII-1/2
  std::vector<StudyOperatorModel> operators;  ///< operator models; the first is the study's own

  /// True when the section names no setting besides the study's own.
  [[nodiscard]] bool empty() const {
    return seeds.empty() && memory_cost_scales.empty() && kappas.empty() && operators.size() <= 1;
  }
};

/// What a robustness run has to simulate.
enum class VariantScope : std::uint8_t {
  kAllStages,  ///< training, stage one and stage two (the setting changes assisted trials)
  kStageOne,   ///< training and stage one only: the setting changes no assisted claim (λ)
};

/// One run of the robustness table: the study with one setting changed.
struct StudyVariant {
  std::string name;   ///< its folder under `OUT/robustness/`, e.g. "kappa-1"
  std::string axis;   ///< "seed", "memory_cost_scale", "kappa" or "operator"
  std::string value;  ///< the setting, as the table prints it
  VariantScope scope = VariantScope::kAllStages;
};

/// Reads a `robustness:` map (keys `seeds`, `memory_cost_scale`, `kappa`, `operators`) of a
/// study whose groups are `groups` (the names a `profile:` map may use). Throws
/// `telos::InputError` naming file:line:column and key for anything else.
[[nodiscard]] StudyRobustness read_robustness(const YamlNode& node,
                                              const std::vector<std::string>& groups);

/// The runs the robustness table needs beyond the study itself, in table order. A value equal
/// to the study's own (its seed; λ and κ of every scenario file it names; the first operator
/// model) is the study itself and is not run again. λ changes only the memory-based estimator,
/// which never drives assistance, so a λ run stops after stage one; κ runs are whole studies,
/// and the report combines a λ run's memory figures with a κ run's others for the λ × κ grid
/// (stage one is unassisted: its motion is the same under every λ and κ).
[[nodiscard]] std::vector<StudyVariant> robustness_variants(const StudyPlan& plan);

/// The study of `variant`: `base` with its seed, one scenario key or its operator model (model,
/// group profiles, keys) changed on every trial, stage two dropped for
/// `VariantScope::kStageOne`, and a content hash of its own.
[[nodiscard]] StudySpec variant_spec(const StudySpec& base, const StudyVariant& variant);

/// Plans every run of `robustness_variants(plan)` and loads each of its scenario files once
/// with its first trial's keys, so that a setting the scenarios cannot take (a bad `set:` key
/// or value of an operator model) is an error before any trial runs. Throws
/// `telos::InputError` as `study.yaml: robustness run NAME: <the error>`.
void check_robustness(const StudyPlan& plan);

/// What the robustness runs did.
struct RobustnessReport {
  std::size_t runs = 0;    ///< variants in the table (besides the study)
  std::size_t trials = 0;  ///< trials they hold
  std::size_t ran = 0;     ///< trials run by this invocation
  double seconds = 0.0;    ///< wall time (not part of any result)
};

/// Runs every variant of `plan` into `out/robustness/<name>/study.db` (each resumable and
/// thread-count independent as `run_study`), and records the list in `out/study.db`'s
/// `study_info` (key `robustness`, one line per run: name, axis, value, scope). `command` is
/// stored in each variant's database.
RobustnessReport run_robustness(const StudyPlan& plan, const std::filesystem::path& out,
                                const StudyOptions& options, const std::string& command);

}  // namespace telos::scenarios
