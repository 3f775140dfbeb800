#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/operator/control_interface.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/operator_model.hpp"
#include "telos/models/operator/simulated_operator.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/world/scene.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// The `trial` section: the clock and how long a trial may run.
struct TrialSettings {
  double dt_s = 0.01;          ///< tick length (s)
  double time_limit_s = 60.0;  ///< the trial stops after this much simulated time (s)
  std::uint64_t seed = 1;      ///< root seed; `telos run --seed` overrides it
};

/// `assistance` section: which estimator, if any, drives blending (docs/model.md). δ1–δ3 live in
/// the inference configuration, where the metrics read δ1 too.
struct AssistanceSettings {
  std::optional<models::EstimatorKind> estimator;  ///< nothing: teleoperation only ("none")
  /// The autonomy command's linear speed limit v_max (m/s); nothing: `interface.max_linear`.
  std::optional<double> max_linear;
};

/// The `planner` section: how the operator's reference motions are made.
struct PlannerSettings {
  /// "RRTConnect" (default) or another OMPL geometric planner that repeats under a fixed seed;
  /// "straight-line" for a Cartesian straight line to each goal (scenes without obstacles).
  std::string name = "RRTConnect";
  std::int64_t max_iterations = 20000;  ///< the planner stops after this many iterations
  double approach_offset_m = 0.10;      ///< pre-grasp back-off along the grasp axis (m)
  std::uint64_t seed = 1;               ///< seed of every plan, so a scenario plans once
};

/// The `interface` section's input thresholds (docs/operator.md); the speeds are in
/// `Scenario::speeds`. Each applies to one device: the dead zone to the joystick, the pressure
/// thresholds (on |p|, full scale 1) to the Sip-N-Puff.
struct InterfaceThresholds {
  double dead_zone = models::JoystickOptions{}.dead_zone;  ///< `interface.dead_zone`, in [0, 1)
  double soft_threshold = models::SipNPuffOptions{}.soft_threshold;  ///< `interface.soft_threshold`
  /// `interface.dead_band_threshold`
  double dead_band_threshold = models::SipNPuffOptions{}.dead_band_threshold;
  double hard_threshold = models::SipNPuffOptions{}.hard_threshold;  ///< `interface.hard_threshold`
};

/// A scenario file, read and checked: everything one trial needs. A plain value.
struct Scenario {
  std::string name;         ///< `name`, or the file's stem
  std::string description;  ///< `description`, or ""
  std::string source;       ///< the file it was read from
  /// FNV-1a of the document after `--set` overrides, as 16 hex digits: identifies the input.
  std::string content_hash;

  TrialSettings trial;
  models::Scene scene;            ///< `world` and `goals`
  /// Where each goal of `scene` stands in the file (or the `--set` that gave it), for messages.
  std::vector<InputLocation> goal_locations;
  Joints start = Joints::Zero();  ///< `robot.start` (rad)
  double start_gripper = 0.0;     ///< `robot.gripper` (0 open … 1 closed)
  models::InterfaceKind interface = models::InterfaceKind::kJoystick;
  models::InterfaceSpeeds speeds;  ///< `interface.max_linear`, `interface.max_angular`, …
  InterfaceThresholds thresholds;  ///< `interface.dead_zone`, `interface.soft_threshold`, …
  models::OperatorParams operator_params;
  std::string operator_profile = "novice";
  /// `operator.model` (docs/operator.md, Operator models).
  models::OperatorModel operator_model = models::OperatorModel::kBoltzmann;
  /// `operator.log`, relative to the scenario file's folder: the command log `model: log` replays.
  std::filesystem::path operator_log;
  models::IntentSpec intent;  ///< `operator.intent`
  models::InferenceConfig inference;
  AssistanceSettings assistance;
  PlannerSettings planner;
};

/// The Kinova home configuration of docs/robot.md, "Kinematics" (rad).
[[nodiscard]] Joints kinova_home();

/// Reads and checks the scenario at `path` with `overrides` applied. Every problem throws
/// `telos::InputError` as `file:line:column: key.path: what was expected` (an unknown key, a
/// wrong type, a missing required key, an out-of-range value, duplicate goal names, a goal
/// outside the arm's reach, a start configuration out of limits or in collision).
[[nodiscard]] Scenario load_scenario(const std::filesystem::path& path,
                                     const std::vector<Override>& overrides = {});
/// As `load_scenario`, from an already parsed document.
[[nodiscard]] Scenario read_scenario(const YamlNode& root);

}  // namespace telos::scenarios
