#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "telos/models/inference/annealing.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::models {

/// A parameter that a cross-validated fit can personalise, with the range it is searched over,
/// its annealing step sizes (units of the parameter) and the estimators that read it.
struct FitParameter {
  std::string_view key;  ///< below "inference.", e.g. "beta"
  double lo = 0.0;
  double hi = 1.0;
  double initial_step = 0.1;
  double final_step = 1e-3;
  std::uint8_t readers = 0;  ///< bit `1 << EstimatorKind` for every estimator that reads it

  /// True when `estimator`'s beliefs depend on this parameter.
  [[nodiscard]] bool read_by(EstimatorKind estimator) const {
    return (readers >> static_cast<unsigned>(estimator) & 1U) != 0;
  }
};

/// The fittable parameters: beta [0, 20] (rbii-2), switch_rate_hz [0, 2] Hz, kappa [0, 100] 1/m,
/// window_s [0.1, 5] s, idle_action_weight [0, 1], idle_switch_scale [0, 1] (rbii-2 and
/// rbii-2-adaptive; all but the window and w also rbii-1), memory_cost_scale [0, 500] 1/m
/// (memory), beta_grid_min [0.01, 1] and beta_grid_max [5, 200] 1/rad (rbii-2-adaptive),
/// progress_beta [0, 500] s/m (rbii-2).
[[nodiscard]] std::span<const FitParameter> fit_parameters();
/// The fittable parameter called `key`, or nothing.
[[nodiscard]] std::optional<FitParameter> find_fit_parameter(std::string_view key);
/// The value `config` gives `key` (a switch rate that is not set reads as 0).
/// @pre `find_fit_parameter(key)`.
[[nodiscard]] double fit_parameter_value(const InferenceConfig& config, std::string_view key);
/// Sets `key` in `config`; setting the switch rate makes the transition use it instead of Δ.
/// @pre `find_fit_parameter(key)`.
void set_fit_parameter(InferenceConfig* config, std::string_view key, double value);
/// The estimator a fit of `keys` scores when none is named: memory when every key is read by
/// memory alone (memory_cost_scale), else rbii-2.
[[nodiscard]] EstimatorKind default_fit_estimator(std::span<const std::string> keys);

/// How a fit combines the per-log log-losses of a set of logs into one number.
enum class LossAggregate : std::uint8_t {
  kMean,    ///< their mean (Eq. 8's objective, the default)
  kMedian,  ///< their median (the mean of the two middle ones for an even count): a few logs
            ///< whose labels the commands contradict throughout cannot pull the fit toward timid
            ///< parameters (docs/model.md, `telos fit`)
};

/// The name of an aggregate as on the command line: "mean" or "median".
[[nodiscard]] std::string_view loss_aggregate_name(LossAggregate aggregate);
/// The aggregate called `name`, or nothing.
[[nodiscard]] std::optional<LossAggregate> parse_loss_aggregate(std::string_view name);

/// Labelled logs and one estimator's mean log-loss over any subset of them for any
/// configuration (docs/model.md, `telos fit`: the β fit generalised to several parameters and
/// to every probabilistic estimator; RBII-2 by default). The β-, κ- and Δ-free features of every
/// step are computed once. For RBII-2 an evaluation redoes the moving average only when the window
/// differs from the one the logs were added with; the other estimators are run step by step. An
/// evaluation gives bit for bit the log-loss the estimator of an `EstimatorBank` with that
/// configuration gives.
class LogLossObjective {
 public:
  /// `base` gives every parameter that is not varied; it must be valid for `n_goals` (throws
  /// `telos::InputError` otherwise). @pre n_goals >= 1; `estimator` is not the amnesic
  /// baseline (it has no log-loss).
  LogLossObjective(const InferenceConfig& base, std::size_t n_goals,
                   EstimatorKind estimator = EstimatorKind::kRbii2);

  /// Adds one log: its step features and the true goal of each step.
  /// @pre equal sizes, at least one step, each feature sized for the goal count, goals in range.
  void add_log(std::vector<StepFeatures> features, std::vector<std::size_t> true_goals);

  [[nodiscard]] std::size_t log_count() const { return logs_.size(); }
  [[nodiscard]] std::size_t goal_count() const { return n_; }
  [[nodiscard]] std::size_t step_count() const;
  [[nodiscard]] const InferenceConfig& base() const { return base_; }
  /// The estimator whose log-loss this objective is.
  [[nodiscard]] EstimatorKind estimator() const { return estimator_; }
  /// How `mean_log_loss` combines the logs' losses (the mean unless set).
  [[nodiscard]] LossAggregate aggregate() const { return aggregate_; }
  void set_aggregate(LossAggregate aggregate) { aggregate_ = aggregate; }

  /// The mean (or, with `LossAggregate::kMedian`, the median) over the logs `subset` (indices)
  /// of each log's mean per-step log-loss (Eq. 16) of the estimator under `config`.
  /// @pre config valid for the goal count; subset non-empty, in range.
  [[nodiscard]] double mean_log_loss(const InferenceConfig& config,
                                     std::span<const std::size_t> subset) const;

 private:
  struct Log {
    std::vector<StepFeatures> features;
    std::vector<std::size_t> true_goal;
    std::vector<double> mean_angle;       // per step, n values: ā(g) under the base window
    std::vector<double> lowest_mean;      // per step: min_g ā(g), when has_action
    std::vector<double> lowest_distance;  // per step: min_g θ^d(g), NaN if one is not finite
    std::vector<char> has_action;
  };
  [[nodiscard]] double log_loss(const Log& log, const InferenceConfig& config) const;
  [[nodiscard]] double estimator_log_loss(const Log& log, const Estimator& estimator) const;

  InferenceConfig base_;
  std::size_t n_;
  EstimatorKind estimator_;
  LossAggregate aggregate_ = LossAggregate::kMean;
  std::vector<double> log_prior_;
  std::vector<Log> logs_;
};

/// What a fit says about one parameter at its fitted value.
struct ParameterDiagnosis {
  bool at_lower_bound = false;  ///< within 1 % of the range's width of its lower end
  bool at_upper_bound = false;  ///< … of its upper end
  /// The objective changes by less than `kFlatObjective` along the whole range with the other
  /// parameters at their fitted values: the logs cannot identify this parameter.
  bool flat = false;
};

/// Below this spread (nats of mean log-loss) over a parameter's range the objective is flat.
inline constexpr double kFlatObjective = 1e-3;

/// Options of `fit_parameters_cv`.
struct CrossValidationOptions {
  std::vector<std::string> keys;  ///< the parameters to fit (keys of `fit_parameters()`)
  std::size_t folds = 5;          ///< K: logs are dealt to folds in order, log i to fold i mod K
  std::uint64_t seed = 1;         ///< root seed of the annealing streams
  AnnealingSchedule schedule;     ///< 160 proposals after the coarse grid
};

/// A search's fitted values on some logs.
struct ParameterValues {
  std::vector<double> values;  ///< one per fitted key, in `CrossValidationOptions::keys` order
  double loss = 0.0;           ///< the mean log-loss they reach on the logs they were fitted on
  int evaluations = 0;
};

/// One fold of a cross-validation.
struct FoldResult {
  std::vector<std::size_t> held_out;   ///< the indices of the held-out logs
  ParameterValues fit;                 ///< fitted on the other folds
  double held_out_loss = 0.0;          ///< the fit's mean log-loss on the held-out logs
  double held_out_loss_at_base = 0.0;  ///< the base configuration's, on the same logs
};

/// The outcome of `fit_parameters_cv`.
struct CrossValidatedFit {
  EstimatorKind estimator = EstimatorKind::kRbii2;  ///< the objective's estimator
  std::vector<std::string> keys;
  ParameterValues fit;              ///< fitted on every log: the values to use
  double loss_at_base = 0.0;        ///< the base configuration's mean log-loss on every log
  std::vector<FoldResult> folds;    ///< K folds
  double mean_held_out_loss = 0.0;  ///< mean over folds of `held_out_loss`
  double mean_held_out_loss_at_base = 0.0;
  std::vector<ParameterDiagnosis> diagnosis;  ///< per key, at `fit`'s values
  int evaluations = 0;                        ///< objective evaluations in all
};

/// The values of `keys` minimising the mean log-loss over the logs `subset`: the base
/// configuration's values (when inside the ranges, and when the base sets a switch rate if one
/// is fitted: Δ per step is not a rate), then a coarse grid over the box of their
/// ranges (9, 6, 4, 3, then 2 points per parameter for 1, 2, 3, 4, 5+ parameters), then
/// simulated annealing from the best point so far, drawing from `rng` only. The result is then
/// never worse on `subset` than the base values.
/// @pre keys non-empty and fittable; subset non-empty.
[[nodiscard]] ParameterValues fit_parameter_values(const LogLossObjective& objective,
                                                   std::span<const std::string> keys,
                                                   std::span<const std::size_t> subset,
                                                   const AnnealingSchedule& schedule,
                                                   RandomStream& rng);

/// K-fold cross-validated personalisation: for each fold, fits on the other folds and scores
/// the held-out logs; then fits on every log and diagnoses each parameter. Seeded: the same
/// logs, base and options give the same result. Throws `telos::InputError` for an unknown or
/// repeated key, a key the objective's estimator does not read, K < 2, or fewer logs than folds.
[[nodiscard]] CrossValidatedFit fit_parameters_cv(const LogLossObjective& objective,
                                                  const CrossValidationOptions& options);

}  // namespace telos::models
