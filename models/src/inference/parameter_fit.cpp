#include "telos/models/inference/parameter_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/inference/action_source.hpp"
#include "telos/models/inference/belief.hpp"
#include "telos/models/inference/progress_source.hpp"
#include "telos/models/inference/range_ends.hpp"
#include "telos/models/inference/transition.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models {

namespace {

constexpr std::uint8_t bit(EstimatorKind k) {
  return static_cast<std::uint8_t>(1U << static_cast<unsigned>(k));
}
constexpr std::uint8_t kMemory = bit(EstimatorKind::kMemory);
constexpr std::uint8_t kRbii1 = bit(EstimatorKind::kRbii1);
constexpr std::uint8_t kRbii2 = bit(EstimatorKind::kRbii2);
constexpr std::uint8_t kAdaptive = bit(EstimatorKind::kRbii2Adaptive);

constexpr std::array<FitParameter, 10> kFitParameters = {{
    {"beta", 0.0, 20.0, 4.0, 0.01, kRbii2},
    {"switch_rate_hz", 0.0, 2.0, 0.4, 0.001, kRbii1 | kRbii2 | kAdaptive},
    {"kappa", 0.0, 100.0, 20.0, 0.05, kRbii1 | kRbii2 | kAdaptive},
    {"window_s", 0.1, 5.0, 1.0, 0.005, kRbii2 | kAdaptive},
    {"idle_action_weight", 0.0, 1.0, 0.2, 0.001, kRbii2 | kAdaptive},
    {"idle_switch_scale", 0.0, 1.0, 0.2, 0.001, kRbii1 | kRbii2 | kAdaptive},
    {"memory_cost_scale", 0.0, 500.0, 100.0, 0.05, kMemory},
    {"beta_grid_min", 0.01, 1.0, 0.2, 0.001, kAdaptive},
    {"beta_grid_max", 5.0, 200.0, 40.0, 0.05, kAdaptive},
    {"progress_beta", 0.0, 500.0, 100.0, 0.05, kRbii2},
}};

std::string known_keys(std::optional<EstimatorKind> reader = std::nullopt) {
  std::string s;
  for (const auto& p : kFitParameters) {
    if (!reader || p.read_by(*reader)) s += (s.empty() ? "" : ", ") + std::string(p.key);
  }
  return s;
}

// Points per parameter of the coarse grid: at most 81 evaluations for up to four parameters.
std::size_t grid_points(std::size_t dims) {
  constexpr std::array<std::size_t, 5> kPoints = {1, 9, 6, 4, 3};
  return dims < kPoints.size() ? kPoints[dims] : 2;
}

}  // namespace

std::span<const FitParameter> fit_parameters() { return kFitParameters; }

std::string_view loss_aggregate_name(LossAggregate aggregate) {
  return aggregate == LossAggregate::kMedian ? "median" : "mean";
}

std::optional<LossAggregate> parse_loss_aggregate(std::string_view name) {
  if (name == "mean") return LossAggregate::kMean;
  if (name == "median") return LossAggregate::kMedian;
  return std::nullopt;
}

std::optional<FitParameter> find_fit_parameter(std::string_view key) {
  for (const auto& p : kFitParameters) {
    if (p.key == key) return p;
  }
  return std::nullopt;
}

double fit_parameter_value(const InferenceConfig& config, std::string_view key) {
  if (key == "switch_rate_hz") return config.switch_rate_hz.value_or(0.0);
  const auto p = find_inference_parameter(key);
  TELOS_CHECK(p.has_value(), "a fittable parameter is an inference parameter");
  return config.*(p->member);
}

void set_fit_parameter(InferenceConfig* config, std::string_view key, double value) {
  if (key == "switch_rate_hz") {
    config->switch_rate_hz = value;
    return;
  }
  const auto p = find_inference_parameter(key);
  TELOS_CHECK(p.has_value(), "a fittable parameter is an inference parameter");
  config->*(p->member) = value;
}

EstimatorKind default_fit_estimator(std::span<const std::string> keys) {
  const bool memory_only =
      !keys.empty() && std::all_of(keys.begin(), keys.end(), [](const auto& k) {
        const auto p = find_fit_parameter(k);
        return p && p->readers == kMemory;
      });
  return memory_only ? EstimatorKind::kMemory : EstimatorKind::kRbii2;
}

LogLossObjective::LogLossObjective(const InferenceConfig& base, std::size_t n_goals,
                                   EstimatorKind estimator)
    : base_(base), n_(n_goals), estimator_(estimator) {
  TELOS_CHECK(estimator != EstimatorKind::kAmnesic, "an estimator with a log-loss");
  base_.validate(n_goals);
  log_prior_.resize(n_goals);
  log_prior(base_, log_prior_);
}

std::size_t LogLossObjective::step_count() const {
  std::size_t k = 0;
  for (const auto& log : logs_) k += log.true_goal.size();
  return k;
}

void LogLossObjective::add_log(std::vector<StepFeatures> features,
                               std::vector<std::size_t> true_goals) {
  TELOS_CHECK(!features.empty() && features.size() == true_goals.size(),
              "a labelled log with at least one step");
  Log log;
  log.features = std::move(features);
  log.true_goal = std::move(true_goals);
  AngleWindow window;
  window.reset(n_, expected_window_samples(base_.window_s, base_.rate_hz));
  std::vector<double> mean(n_);
  log.mean_angle.reserve(log.features.size() * n_);
  for (std::size_t i = 0; i < log.features.size(); ++i) {
    TELOS_CHECK(log.features[i].size() == n_ && log.true_goal[i] < n_,
                "one feature per goal, goal in range");
    double lowest = 0.0;
    const bool has =
        ActionSource::update_mean(log.features[i], base_.window_s, &window, mean, &lowest);
    log.mean_angle.insert(log.mean_angle.end(), mean.begin(), mean.end());
    log.lowest_mean.push_back(lowest);
    log.lowest_distance.push_back(lowest_if_finite(log.features[i].distance));
    log.has_action.push_back(has ? 1 : 0);
  }
  logs_.push_back(std::move(log));
}

double LogLossObjective::log_loss(const Log& log, const InferenceConfig& config) const {
  // The same arithmetic as RbiiEstimator over ProximitySource, ActionSource and, when
  // β_p > 0, ProgressSource, fused in that order.
  const bool cached_window = config.window_s == base_.window_s;
  AngleWindow window;
  if (!cached_window) window.reset(n_, expected_window_samples(config.window_s, config.rate_hz));
  Belief belief(n_);
  std::vector<double> fused(n_);
  std::vector<double> action(n_);
  // Δ is a function of the step's length and whether it has a command: a log's steps mostly
  // repeat the last step's, so a switch rate's expm1 is taken once per change.
  double last_dt = std::numeric_limits<double>::quiet_NaN();
  bool last_commanded = false;
  double last_delta = 0.0;
  const auto step_delta = [&](double dt, bool commanded) {
    if (dt != last_dt || commanded != last_commanded) {
      last_delta = config.step_delta(n_, dt, commanded);
      last_dt = dt;
      last_commanded = commanded;
    }
    return last_delta;
  };
  double loss = 0.0;
  for (std::size_t i = 0; i < log.features.size(); ++i) {
    const StepFeatures& f = log.features[i];
    // As ProximitySource::fuse and ActionSource::fuse (the largest of scale · x is
    // scale · min x for scale <= 0), with the minima cached per step.
    const double proximity_scale = -config.kappa;
    if (std::isfinite(log.lowest_distance[i] * proximity_scale)) {
      fuse_scaled(f.distance, log.lowest_distance[i], proximity_scale, fused, true);
    } else {
      for (std::size_t g = 0; g < n_; ++g) fused[g] = -config.kappa * f.distance[g];
      shift_to_zero_max(fused);
    }
    bool has = false;
    double lowest = 0.0;
    std::span<const double> mean = action;
    if (cached_window) {
      has = log.has_action[i] != 0;
      mean = std::span<const double>(&log.mean_angle[i * n_], n_);
      lowest = log.lowest_mean[i];
    } else {
      has = ActionSource::update_mean(f, config.window_s, &window, action, &lowest);
    }
    // As ActionSource: an idle step's stale window counts with weight w (0: not at all).
    const double w = f.action_valid ? 1.0 : config.idle_action_weight;
    if (has && w > 0.0) {
      fuse_scaled(mean, lowest, ActionSource::action_scale(w, config.beta), fused, false);
    }
    if (config.progress_beta > 0.0 && ProgressSource::values(f, config.progress_beta, action)) {
      fuse_log_likelihood(action, fused);
    }
    const double delta =
        i == 0 ? 0.0 : step_delta(f.time_s - log.features[i - 1].time_s, f.action_valid);
    rbii_update(fused, delta, log_prior_, i == 0, &belief);
    loss += step_log_loss(belief.probability(log.true_goal[i]));
  }
  return loss / static_cast<double>(log.features.size());
}

double LogLossObjective::estimator_log_loss(const Log& log, const Estimator& estimator) const {
  EstimatorState state;
  estimator.reset(n_, &state);
  double loss = 0.0;
  for (std::size_t i = 0; i < log.features.size(); ++i) {
    estimator.step(log.features[i], &state);
    loss += step_log_loss(state.belief.probability(log.true_goal[i]));
  }
  return loss / static_cast<double>(log.features.size());
}

double LogLossObjective::mean_log_loss(const InferenceConfig& config,
                                       std::span<const std::size_t> subset) const {
  TELOS_CHECK(!subset.empty(), "the objective needs a log");
  // RBII-2 has its own loop over the cached features; the others run as the bank runs them.
  std::optional<EstimatorBank> bank;
  if (estimator_ != EstimatorKind::kRbii2) bank.emplace(config);
  const auto one = [&](std::size_t k) {
    TELOS_CHECK(k < logs_.size(), "a log index in range");
    return bank ? estimator_log_loss(logs_[k], bank->estimator(estimator_))
                : log_loss(logs_[k], config);
  };
  if (aggregate_ == LossAggregate::kMedian) {
    std::vector<double> losses;
    losses.reserve(subset.size());
    for (const std::size_t k : subset) losses.push_back(one(k));
    std::sort(losses.begin(), losses.end());
    const std::size_t m = losses.size() / 2;
    return losses.size() % 2 == 1 ? losses[m] : 0.5 * (losses[m - 1] + losses[m]);
  }
  double total = 0.0;
  for (const std::size_t k : subset) total += one(k);
  return total / static_cast<double>(subset.size());
}

namespace {

InferenceConfig with_values(const InferenceConfig& base, std::span<const std::string> keys,
                            std::span<const double> x) {
  InferenceConfig c = base;
  for (std::size_t i = 0; i < keys.size(); ++i) set_fit_parameter(&c, keys[i], x[i]);
  return c;
}

std::vector<FitParameter> parameters_of(std::span<const std::string> keys) {
  std::vector<FitParameter> out;
  for (const auto& k : keys) {
    const auto p = find_fit_parameter(k);
    TELOS_CHECK(p.has_value(), "a fittable parameter");
    out.push_back(*p);
  }
  return out;
}

double grid_value(const FitParameter& p, std::size_t i, std::size_t points) {
  if (points <= 1) return p.lo;
  return p.lo + (p.hi - p.lo) * static_cast<double>(i) / static_cast<double>(points - 1);
}

}  // namespace

ParameterValues fit_parameter_values(const LogLossObjective& objective,
                                     std::span<const std::string> keys,
                                     std::span<const std::size_t> subset,
                                     const AnnealingSchedule& schedule, RandomStream& rng) {
  TELOS_CHECK(!keys.empty(), "at least one parameter to fit");
  const std::vector<FitParameter> params = parameters_of(keys);
  const std::size_t d = params.size();
  const auto f = [&](std::span<const double> x) {
    return objective.mean_log_loss(with_values(objective.base(), keys, x), subset);
  };
  // The base configuration's own values first (when they lie in the ranges), so that the fit
  // is never worse than them on the logs it is fitted on; then a coarse grid, in odometer
  // order; ties keep the earlier point.
  const std::size_t points = grid_points(d);
  std::vector<std::size_t> index(d, 0);
  std::vector<double> x(d);
  std::vector<double> best_x;
  double best = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  bool base_in_range = true;
  for (std::size_t i = 0; i < d; ++i) {
    x[i] = fit_parameter_value(objective.base(), keys[i]);
    // A base without a switch rate uses Δ per step, which no rate reproduces.
    const bool has_value = keys[i] != "switch_rate_hz" || objective.base().switch_rate_hz;
    base_in_range = base_in_range && has_value && x[i] >= params[i].lo && x[i] <= params[i].hi;
  }
  if (base_in_range) {
    best = f(x);
    best_x = x;
    ++evaluations;
  }
  for (;;) {
    for (std::size_t i = 0; i < d; ++i) x[i] = grid_value(params[i], index[i], points);
    const double v = f(x);
    ++evaluations;
    if (v < best) {
      best = v;
      best_x = x;
    }
    std::size_t k = 0;
    while (k < d && ++index[k] == points) index[k++] = 0;
    if (k == d) break;
  }
  std::vector<SearchDimension> dims;
  for (std::size_t i = 0; i < d; ++i) {
    dims.push_back(
        {params[i].lo, params[i].hi, best_x[i], params[i].initial_step, params[i].final_step});
  }
  const SearchResult found = anneal(f, dims, schedule, rng);
  ParameterValues out{best_x, best, evaluations + found.evaluations};
  if (found.value < best) {
    out.values = found.x;
    out.loss = found.value;
  }
  return out;
}

namespace {

void check_options(const LogLossObjective& objective, const CrossValidationOptions& o) {
  if (o.keys.empty()) throw InputError("--params: expected at least one parameter to fit");
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    if (!find_fit_parameter(o.keys[i])) {
      throw InputError("--params: unknown parameter '" + o.keys[i] +
                       "'; expected one or more of: " + known_keys());
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (o.keys[j] == o.keys[i]) {
        throw InputError("--params: parameter '" + o.keys[i] + "' is named twice");
      }
    }
    const EstimatorKind e = objective.estimator();
    if (!find_fit_parameter(o.keys[i])->read_by(e)) {
      throw InputError("--params: " + std::string(estimator_name(e)) + " does not read '" +
                       o.keys[i] + "'; its fittable parameters: " + known_keys(e));
    }
  }
  if (o.folds < 2) {
    throw InputError("--folds: expected at least 2 folds, got " + std::to_string(o.folds));
  }
  if (objective.log_count() < o.folds) {
    throw InputError("--folds: expected at least as many logs as folds (" +
                     std::to_string(o.folds) + "), got " + std::to_string(objective.log_count()) +
                     " logs");
  }
}

ParameterDiagnosis diagnose(const LogLossObjective& objective, std::span<const std::string> keys,
                            std::span<const double> values, std::size_t which,
                            std::span<const std::size_t> all) {
  const FitParameter p = *find_fit_parameter(keys[which]);
  const double v = values[which];
  const RangeEnds ends = range_ends(v, p.lo, p.hi);
  ParameterDiagnosis d;
  d.at_lower_bound = ends.at_lower;
  d.at_upper_bound = ends.at_upper;
  // A profile of the objective along this parameter's range, the others held at their values.
  constexpr std::size_t kProfilePoints = 9;
  std::vector<double> x(values.begin(), values.end());
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (std::size_t i = 0; i < kProfilePoints; ++i) {
    x[which] = grid_value(p, i, kProfilePoints);
    const double f = objective.mean_log_loss(with_values(objective.base(), keys, x), all);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  d.flat = hi - lo < kFlatObjective;
  return d;
}

}  // namespace

CrossValidatedFit fit_parameters_cv(const LogLossObjective& objective,
                                    const CrossValidationOptions& o) {
  check_options(objective, o);
  CrossValidatedFit out;
  out.estimator = objective.estimator();
  out.keys = o.keys;
  std::vector<std::size_t> all(objective.log_count());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  for (std::size_t k = 0; k < o.folds; ++k) {
    FoldResult fold;
    std::vector<std::size_t> train;
    for (const std::size_t i : all) (i % o.folds == k ? fold.held_out : train).push_back(i);
    RandomStream rng = RandomStream::derive(o.seed, "fit", k);
    fold.fit = fit_parameter_values(objective, o.keys, train, o.schedule, rng);
    fold.held_out_loss = objective.mean_log_loss(
        with_values(objective.base(), o.keys, fold.fit.values), fold.held_out);
    fold.held_out_loss_at_base = objective.mean_log_loss(objective.base(), fold.held_out);
    out.evaluations += fold.fit.evaluations + 2;
    out.mean_held_out_loss += fold.held_out_loss / static_cast<double>(o.folds);
    out.mean_held_out_loss_at_base += fold.held_out_loss_at_base / static_cast<double>(o.folds);
    out.folds.push_back(std::move(fold));
  }
  RandomStream rng = RandomStream::derive(o.seed, "fit", o.folds);
  out.fit = fit_parameter_values(objective, o.keys, all, o.schedule, rng);
  out.loss_at_base = objective.mean_log_loss(objective.base(), all);
  out.evaluations += out.fit.evaluations + 1;
  for (std::size_t i = 0; i < o.keys.size(); ++i) {
    out.diagnosis.push_back(diagnose(objective, o.keys, out.fit.values, i, all));
  }
  return out;
}

}  // namespace telos::models
