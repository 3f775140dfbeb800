#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace telos::models {

/// Which twist components the action source compares (docs/model.md, "Boltzmann-rational action").
enum class ActionSubspace : std::uint8_t {
  kActiveMode,  ///< only the components the active control mode commands (the default)
  kFull,        ///< all six components, whatever the mode
};

/// The name of a subspace as written in files: "active-mode" or "full".
[[nodiscard]] std::string_view action_subspace_name(ActionSubspace subspace);
/// The subspace called `name`, or nothing.
[[nodiscard]] std::optional<ActionSubspace> parse_action_subspace(std::string_view name);

/// Every parameter of intent inference and arbitration, with its default (docs/model.md).
/// One value of this struct configures all four estimators, the α schedule and β fitting.
struct InferenceConfig {
  double delta = 0.1;  ///< Δ: probability of a change of goal per inference step
  /// h: rate of goal changes per second (Hz). When set, each step's Δ is
  /// `(n−1)/n · (1 − exp(−h·Δt·n/(n−1)))` from that step's own Δt and `delta` is not used
  /// (docs/model.md, "Δ per step or a switch rate per second"); a file may not set both.
  std::optional<double> switch_rate_hz;
  double beta = 1.0;                 ///< β: rationality index of the action model (1/rad)
  double kappa = 2.0;                ///< κ: proximity scale (1/m); does not follow max_distance
  double max_distance = 1.0;         ///< D: amnesic hinge distance (m)
  double window_s = 2.0;             ///< W: moving-average window of the action angle (s)
  double memory_cost_scale = 100.0;  ///< λ: memory-based path cost per metre (1/m)
  double delta1 = 0.3;               ///< δ1: confidence above which a prediction is confident
  double delta2 = 0.9;               ///< δ2: confidence at which α reaches δ3
  double delta3 = 0.7;               ///< δ3: largest blending weight α
  ActionSubspace subspace = ActionSubspace::kActiveMode;
  double rate_hz = 10.0;  ///< inference steps per second in simulation (Hz)
  /// rbii-2-adaptive's grid of β values: `beta_grid_points` log-spaced in
  /// [beta_grid_min, beta_grid_max] (1/rad); one point means β = beta_grid_min.
  double beta_grid_min = 0.05;
  double beta_grid_max = 20.0;
  double beta_grid_points = 16;  ///< a whole number in [1, 256]
  /// w ∈ [0, 1]: the weight of the action source's windowed observation at a step that brings
  /// no command sample of its own (an idle row). 1 (the paper's reading, the default): every
  /// step counts the window's mean; 0: only steps with a command are action evidence.
  double idle_action_weight = 1.0;
  /// s ∈ [0, 1]: how fast the transition's clock runs at a step without a command sample, as a
  /// fraction of that step (switch rate: Δ(s·Δt); Δ per step: s·Δ). 1 (the default): always at
  /// full speed; 0: a person who is not commanding does not change goal.
  double idle_switch_scale = 1.0;
  /// β_p >= 0 (s/m): weight of RBII-2's progress likelihood `β_p |u_h| cos a(g)`, the rate at
  /// which the step's own command closes in on g along u_r(g) (docs/model.md, "Progress"). 0
  /// (the default): no progress source, RBII-2 as in the paper.
  double progress_beta = 0.0;
  /// P(g_0): empty for uniform, else one positive weight per goal (normalised when used).
  std::vector<double> prior;

  /// Checks every parameter for `n_goals` goals. Throws `telos::InputError` whose message names
  /// the parameter's key, e.g. "inference.delta: expected a value in [0, 0.5] for 2 goals, got
  /// 0.7". With `n_goals == 0` only the checks that do not depend on the goal count run
  /// (Δ is then only required to lie in [0, 1), and the prior is not checked).
  void validate(std::size_t n_goals) const;

  /// The first problem `validate` would throw for, or nothing: the parameter's full key (e.g.
  /// "inference.delta") and the message without location, so a file reader can point at the
  /// offending line.
  struct Problem {
    std::string key;
    std::string message;
  };
  [[nodiscard]] std::optional<Problem> find_problem(std::size_t n_goals) const;

  /// rbii-2-adaptive's β grid: β_k = min · (max/min)^(k/(K−1)), k = 0 … K−1.
  /// @pre the configuration was validated.
  [[nodiscard]] std::vector<double> beta_grid() const;

  /// The probability of a change of goal over a step of `dt_s` seconds for `n_goals` goals:
  /// `delta`, or the switch rate's Δ(Δt) when `switch_rate_hz` is set. A step without a command
  /// sample (`commanded` false) runs the clock at `idle_switch_scale`: Δ(s·Δt), or s·Δ.
  /// @pre the configuration was validated for `n_goals`; dt_s >= 0.
  [[nodiscard]] double step_delta(std::size_t n_goals, double dt_s, bool commanded = true) const;

  friend bool operator==(const InferenceConfig&, const InferenceConfig&) = default;
};

/// One numeric parameter of `InferenceConfig`, addressed by its key below `inference.`.
struct InferenceParameter {
  std::string_view key;  ///< e.g. "delta" or "window_s"; the full key is "inference.delta"
  double InferenceConfig::*member;
};

/// The numeric parameters (everything but `subspace` and `prior`), in declaration order.
[[nodiscard]] std::span<const InferenceParameter> inference_parameters();

/// The numeric parameter called `key` (without the "inference." prefix), or nothing.
[[nodiscard]] std::optional<InferenceParameter> find_inference_parameter(std::string_view key);

/// The prior as log-probabilities for `n_goals` goals: uniform when `prior` is empty, else the
/// normalised logs of `prior`. Writes `log_prior[0..n_goals)`.
/// @pre `config.validate(n_goals)` passed and `log_prior.size() == n_goals`.
void log_prior(const InferenceConfig& config, std::span<double> log_prior);

}  // namespace telos::models
