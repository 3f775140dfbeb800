#include "telos/models/inference/parameter_fit.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "models/inference/reference_rbii.hpp"
#include "models/inference/synthetic_log.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/inference/range_ends.hpp"
#include "telos/models/inference/rbii_estimator.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"

namespace telos::models {
namespace {

// [0, 20]: 1 % of the width is 0.2, so 0.2 and 19.8 are at the ends, 0.2001 and 19.7999 inside.
TEST(RangeEnds, WithinOnePercentOfTheWidthOfAnEnd) {
  EXPECT_TRUE(range_ends(0.0, 0.0, 20.0).at_lower);
  EXPECT_TRUE(range_ends(0.2, 0.0, 20.0).at_lower);
  EXPECT_FALSE(range_ends(0.2001, 0.0, 20.0).at_lower);
  EXPECT_FALSE(range_ends(0.2, 0.0, 20.0).at_upper);
  EXPECT_TRUE(range_ends(19.8, 0.0, 20.0).at_upper);
  EXPECT_FALSE(range_ends(19.7999, 0.0, 20.0).at_upper);
  EXPECT_FALSE(range_ends(10.0, 0.0, 20.0).at_lower);
  EXPECT_FALSE(range_ends(10.0, 0.0, 20.0).at_upper);
  // [0.05, 20]: 1 % of 19.95 is 0.1995.
  EXPECT_TRUE(range_ends(0.2495, 0.05, 20.0).at_lower);
  EXPECT_FALSE(range_ends(0.25, 0.05, 20.0).at_lower);
}

struct FitLog {  // one log as a fit reads it
  std::vector<StepFeatures> features;
  std::vector<std::size_t> goals;
};

// `count` labelled logs of an operator with β_true = 3 at irregular steps; `cycle_steps` > 0
// makes the goal move on every that many steps, `idle_every` > 0 zeroes every that many commands,
// `change_step` > 0 changes the goal once, to the next one, at that step.
std::vector<FitLog> logs(std::size_t count, std::size_t cycle_steps = 0, std::size_t idle_every = 0,
                         std::size_t change_step = 0) {
  const auto g = testing::three_goals();
  RandomStream rng(77);
  std::vector<FitLog> out;
  for (std::size_t k = 0; k < count; ++k) {
    testing::SyntheticOptions o;
    o.steps = 40;
    o.dt = 0.05 + 0.01 * static_cast<double>(k % 4);
    o.beta_true = 3.0;
    o.first_goal = k % 3;
    o.cycle_steps = cycle_steps;
    o.idle_every = idle_every;
    o.change_step = change_step;
    o.second_goal = (k + 1) % 3;
    FitLog l;
    for (const auto& r : testing::synthetic_log(g, o, rng)) {
      StepFeatures f;
      compute_step_features(testing::input_of(r, g), ActionSubspace::kActiveMode, &f);
      l.features.push_back(f);
      l.goals.push_back(r.true_goal);
    }
    out.push_back(std::move(l));
  }
  return out;
}

LogLossObjective objective_of(const std::vector<FitLog>& data, const InferenceConfig& base,
                              EstimatorKind estimator = EstimatorKind::kRbii2) {
  LogLossObjective obj(base, 3, estimator);
  for (const auto& l : data) obj.add_log(l.features, l.goals);
  return obj;
}

double estimator_loss(const std::vector<FitLog>& data, const InferenceConfig& c,
                      EstimatorKind kind = EstimatorKind::kRbii2) {
  const EstimatorBank bank(c);
  const Estimator& estimator = bank.estimator(kind);
  double total = 0.0;
  for (const auto& l : data) {
    EstimatorState s;
    estimator.reset(3, &s);
    std::vector<StepRecord> records;
    for (std::size_t i = 0; i < l.features.size(); ++i) {
      estimator.step(l.features[i], &s);
      records.push_back(StepRecord::of(s.belief, l.goals[i]));
    }
    total += *compute_metrics(records, c.delta1, true).log_loss;
  }
  return total / static_cast<double>(data.size());
}

struct GridMinimum {
  double value = 0.0;
  double loss = 1e300;
};

// The best of `key` = 0, step, 2 step, …, points · step on `subset`, the rest at the defaults.
GridMinimum dense_grid(const LogLossObjective& obj, std::string_view key, double step, int points,
                       const std::vector<std::size_t>& subset) {
  GridMinimum best;
  for (int k = 0; k <= points; ++k) {
    InferenceConfig c;
    set_fit_parameter(&c, key, step * k);
    const double f = obj.mean_log_loss(c, subset);
    if (f < best.loss) best = {step * k, f};
  }
  return best;
}

TEST(LogLossObjective, EqualsTheRbii2EstimatorsMeanLogLoss) {
  const auto data = logs(4);
  const LogLossObjective obj = objective_of(data, InferenceConfig{});
  EXPECT_EQ(obj.log_count(), 4u);
  EXPECT_EQ(obj.step_count(), 160u);
  const std::vector<std::size_t> all = {0, 1, 2, 3};
  InferenceConfig c;
  EXPECT_EQ(obj.mean_log_loss(c, all), estimator_loss(data, c));
  c.beta = 4.5;
  c.kappa = 7.0;
  c.switch_rate_hz = 0.3;
  EXPECT_EQ(obj.mean_log_loss(c, all), estimator_loss(data, c));
  c.window_s = 0.7;  // not the window the logs were added with: recomputed
  EXPECT_EQ(obj.mean_log_loss(c, all), estimator_loss(data, c));
  // Logs with idle rows, under the options for them, on the cached window and on another.
  const auto idle = logs(4, 0, 3);
  const LogLossObjective idle_obj = objective_of(idle, InferenceConfig{});
  c.idle_action_weight = 0.25;
  c.idle_switch_scale = 0.5;
  EXPECT_EQ(idle_obj.mean_log_loss(c, all), estimator_loss(idle, c));
  c.window_s = 2.0;
  c.idle_action_weight = 0.0;
  c.idle_switch_scale = 0.0;
  EXPECT_EQ(idle_obj.mean_log_loss(c, all), estimator_loss(idle, c));
  EXPECT_NE(idle_obj.mean_log_loss(c, all), idle_obj.mean_log_loss(InferenceConfig{}, all));
  const std::vector<std::size_t> two = {1, 3};
  EXPECT_EQ(obj.mean_log_loss(c, two), estimator_loss({data[1], data[3]}, c));
  c.progress_beta = 30.0;  // RBII-2 with its progress source
  EXPECT_EQ(idle_obj.mean_log_loss(c, all), estimator_loss(idle, c));
  EXPECT_NE(idle_obj.mean_log_loss(c, all), estimator_loss(idle, InferenceConfig{}));
}

// The median aggregate: the middle log's loss for an odd count, the mean of the two middle
// ones for an even count; each log's own loss is the estimator's.
// The objective's RBII-2 loop (minima of the distances and of the window's means cached per
// step) gives bit for bit the mean log-loss of RBII-2 fused and updated step by step, for random
// logs and random β, κ, idle weight, window (the cached window and another) and Δ or switch rate
// (whose Δ the loop computes once per change of the step's length).
RC_GTEST_PROP(LogLossObjective, EqualsTheStepByStepRbii2BitForBit, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 7);
  InferenceConfig base;
  base.delta = *rc::gen::element(0.0, 0.2, 1.0) * (n - 1.0) / n;
  LogLossObjective objective(base, n);
  std::vector<std::vector<StepFeatures>> features;
  std::vector<std::vector<std::size_t>> labels;
  const auto logs = *rc::gen::inRange<std::size_t>(1, 4);
  std::vector<std::size_t> all;
  for (std::size_t k = 0; k < logs; ++k) {
    features.push_back(testing::gen_step_features(n, *rc::gen::inRange<std::size_t>(1, 50)));
    labels.emplace_back();
    for (std::size_t i = 0; i < features.back().size(); ++i) {
      labels.back().push_back(*rc::gen::inRange<std::size_t>(0, n));
    }
    objective.add_log(features.back(), labels.back());
    all.push_back(k);
  }
  InferenceConfig c = base;
  c.beta = *rc::gen::inRange(0, 20001) / 1000.0;
  c.kappa = *rc::gen::element(0.0, 2.0, 37.5);
  c.idle_action_weight = *rc::gen::element(0.0, 0.5, 1.0);
  c.window_s = *rc::gen::element(2.0, 2.0, 0.7);
  if (*rc::gen::arbitrary<bool>()) c.switch_rate_hz = *rc::gen::element(0.3, 1.9);
  c.idle_switch_scale = *rc::gen::element(1.0, 0.25);
  const double expected = testing::reference_mean_log_loss(c, n, features, labels);
  RC_ASSERT(std::bit_cast<std::uint64_t>(objective.mean_log_loss(c, all)) ==
            std::bit_cast<std::uint64_t>(expected));
}

TEST(LogLossObjective, MedianAggregateTakesTheMiddleLogs) {
  const auto data = logs(4, 0, 0, 20);
  LogLossObjective obj = objective_of(data, InferenceConfig{});
  EXPECT_EQ(obj.aggregate(), LossAggregate::kMean);
  obj.set_aggregate(LossAggregate::kMedian);
  InferenceConfig c;
  c.beta = 6.0;
  std::vector<double> each;
  for (std::size_t k = 0; k < 4; ++k) each.push_back(estimator_loss({data[k]}, c));
  std::vector<double> three(each.begin(), each.begin() + 3);
  std::sort(three.begin(), three.end());
  EXPECT_EQ(obj.mean_log_loss(c, std::vector<std::size_t>{0, 1, 2}), three[1]);
  std::vector<double> four = each;
  std::sort(four.begin(), four.end());
  EXPECT_EQ(obj.mean_log_loss(c, std::vector<std::size_t>{0, 1, 2, 3}), 0.5 * (four[1] + four[2]));
  EXPECT_EQ(loss_aggregate_name(LossAggregate::kMedian), "median");
  EXPECT_EQ(parse_loss_aggregate("mean"), LossAggregate::kMean);
  EXPECT_EQ(parse_loss_aggregate("median"), LossAggregate::kMedian);
  EXPECT_FALSE(parse_loss_aggregate("max").has_value());
}

// The objective of the other probabilistic estimators is theirs, bit for bit, and depends on
// exactly the parameters that `FitParameter::read_by` names.
TEST(LogLossObjective, EqualsTheMemoryRbii1AndAdaptiveEstimatorsMeanLogLoss) {
  const auto data = logs(3, 0, 4, 25);
  const std::vector<std::size_t> all = {0, 1, 2};
  for (const EstimatorKind kind :
       {EstimatorKind::kMemory, EstimatorKind::kRbii1, EstimatorKind::kRbii2Adaptive}) {
    SCOPED_TRACE(std::string(estimator_name(kind)));
    const LogLossObjective obj = objective_of(data, InferenceConfig{}, kind);
    EXPECT_EQ(obj.estimator(), kind);
    const double at_defaults = obj.mean_log_loss(InferenceConfig{}, all);
    EXPECT_EQ(at_defaults, estimator_loss(data, InferenceConfig{}, kind));
    for (const FitParameter& p : fit_parameters()) {
      InferenceConfig c;
      set_fit_parameter(&c, p.key, p.lo + 0.37 * (p.hi - p.lo));
      const double f = obj.mean_log_loss(c, all);
      EXPECT_EQ(f, estimator_loss(data, c, kind)) << p.key;
      // Setting a switch rate replaces Δ = 0.1 per step, which changes every RBII.
      EXPECT_EQ(f != at_defaults, p.read_by(kind)) << p.key;
    }
  }
}

TEST(ParameterFit, MemoryCostScaleAgreesWithADenseGrid) {
  // A change of intent half way: the best λ trades early confidence against the switch.
  const LogLossObjective obj =
      objective_of(logs(5, 0, 0, 20), InferenceConfig{}, EstimatorKind::kMemory);
  const std::vector<std::size_t> all = {0, 1, 2, 3, 4};
  const auto [grid_lambda, grid_best] = dense_grid(obj, "memory_cost_scale", 0.5, 1000, all);
  ASSERT_GT(grid_lambda, 1.0);
  ASSERT_LT(grid_lambda, 499.0);
  RandomStream rng(3);
  const std::vector<std::string> keys = {"memory_cost_scale"};
  const auto fit = fit_parameter_values(obj, keys, all, AnnealingSchedule{}, rng);
  EXPECT_NEAR(fit.values[0], grid_lambda, 0.5);
  EXPECT_LE(fit.loss, grid_best + 1e-4);
  // Cross-validated, with the estimator the keys imply.
  EXPECT_EQ(default_fit_estimator(keys), EstimatorKind::kMemory);
  CrossValidationOptions o;
  o.keys = keys;
  const auto cv = fit_parameters_cv(obj, o);
  EXPECT_EQ(cv.estimator, EstimatorKind::kMemory);
  EXPECT_LE(cv.fit.loss, cv.loss_at_base);
  InferenceConfig c;
  c.memory_cost_scale = cv.folds[2].fit.values[0];
  EXPECT_EQ(cv.folds[2].held_out_loss, obj.mean_log_loss(c, cv.folds[2].held_out));
}

TEST(ParameterFit, OneParameterAgreesWithADenseGrid) {
  const LogLossObjective obj = objective_of(logs(5), InferenceConfig{});
  const std::vector<std::size_t> all = {0, 1, 2, 3, 4};
  const auto [grid_beta, grid_best] = dense_grid(obj, "beta", 0.05, 400, all);
  RandomStream rng(3);
  const std::vector<std::string> keys = {"beta"};
  const auto fit = fit_parameter_values(obj, keys, all, AnnealingSchedule{}, rng);
  ASSERT_EQ(fit.values.size(), 1u);
  EXPECT_NEAR(fit.values[0], grid_beta, 0.05);
  EXPECT_LE(fit.loss, grid_best + 1e-4);
  // The base point, the coarse grid, then the annealing's start and 160 proposals.
  EXPECT_EQ(fit.evaluations, 1 + 9 + 161);
}

TEST(ParameterFit, CrossValidationIsSeededAndDealsLogsToFolds) {
  const LogLossObjective obj = objective_of(logs(6), InferenceConfig{});
  CrossValidationOptions o;
  o.keys = {"beta", "switch_rate_hz"};
  o.folds = 3;
  o.schedule.iterations = 40;
  const auto a = fit_parameters_cv(obj, o);
  const auto b = fit_parameters_cv(obj, o);
  ASSERT_EQ(a.folds.size(), 3u);
  EXPECT_EQ(a.folds[1].held_out, (std::vector<std::size_t>{1, 4}));
  EXPECT_EQ(a.fit.values, b.fit.values);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(a.folds[k].fit.values, b.folds[k].fit.values);
    EXPECT_EQ(a.folds[k].held_out_loss, b.folds[k].held_out_loss);
    // The held-out loss is the fitted configuration's on exactly those logs.
    InferenceConfig c;
    c.beta = a.folds[k].fit.values[0];
    c.switch_rate_hz = a.folds[k].fit.values[1];
    EXPECT_EQ(a.folds[k].held_out_loss, obj.mean_log_loss(c, a.folds[k].held_out));
  }
  // Fitting never does worse than the defaults on the logs it was fitted on.
  EXPECT_LE(a.fit.loss, a.loss_at_base);
}

TEST(ParameterFit, FlagsARateAtItsBoundAndAParameterTheLogsCannotIdentify) {
  // One goal the whole way: no change of intent, so the best switch rate is 0.
  auto data = logs(4);
  CrossValidationOptions o;
  o.keys = {"beta", "switch_rate_hz"};
  o.folds = 2;
  o.schedule.iterations = 40;
  const auto steady = fit_parameters_cv(objective_of(data, InferenceConfig{}), o);
  EXPECT_TRUE(steady.diagnosis[1].at_lower_bound) << steady.fit.values[1];
  EXPECT_FALSE(steady.diagnosis[0].flat);
  EXPECT_FALSE(steady.diagnosis[1].flat);
  // Goals that change every 10 steps need a switch rate well inside the range.
  const auto cycling = fit_parameters_cv(objective_of(logs(4, 10), InferenceConfig{}), o);
  EXPECT_FALSE(cycling.diagnosis[1].at_lower_bound) << cycling.fit.values[1];
  EXPECT_GT(cycling.fit.values[1], 0.05);
  // Without a single action sample β changes nothing: flat.
  for (auto& l : data) {
    for (auto& f : l.features) f.action_valid = false;
  }
  o.keys = {"beta"};
  const auto blind = fit_parameters_cv(objective_of(data, InferenceConfig{}), o);
  EXPECT_TRUE(blind.diagnosis[0].flat);
}

// A base configuration better than every point of the coarse grid (the optimum of a full
// search, off the grid): the fit starts from it, so even a one-proposal annealing cannot return
// anything worse.
TEST(ParameterFit, TriesTheBasePointFirst) {
  const auto data = logs(4, 0, 3);
  const std::vector<std::size_t> all = {0, 1, 2, 3};
  const std::vector<std::string> keys = {"beta", "kappa", "idle_action_weight"};
  RandomStream search_rng(4);
  const auto best =
      fit_parameter_values(objective_of(data, InferenceConfig{}), keys, all, {}, search_rng);
  InferenceConfig base;
  base.beta = best.values[0];
  base.kappa = best.values[1];
  base.idle_action_weight = best.values[2];
  const LogLossObjective obj = objective_of(data, base);
  double grid_best = 1e300;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      for (int k = 0; k < 4; ++k) {
        InferenceConfig c = base;
        c.beta = 20.0 * i / 3.0;
        c.kappa = 100.0 * j / 3.0;
        c.idle_action_weight = k / 3.0;
        grid_best = std::min(grid_best, obj.mean_log_loss(c, all));
      }
    }
  }
  const double at_base = obj.mean_log_loss(base, all);
  ASSERT_LT(at_base, grid_best);
  RandomStream rng(9);
  AnnealingSchedule schedule;
  schedule.iterations = 1;
  const auto fit = fit_parameter_values(obj, keys, all, schedule, rng);
  EXPECT_LE(fit.loss, at_base);
  EXPECT_EQ(fit.evaluations, 1 + 64 + 2);
}

TEST(ParameterFit, BadOptionsAreInputErrors) {
  const LogLossObjective obj = objective_of(logs(3), InferenceConfig{});
  const auto message = [&](CrossValidationOptions o) {
    try {
      (void)fit_parameters_cv(obj, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CrossValidationOptions o;
  o.keys = {"beta", "gamma"};
  o.folds = 3;
  EXPECT_EQ(message(o),
            "--params: unknown parameter 'gamma'; expected one or more of: beta, switch_rate_hz, "
            "kappa, window_s, idle_action_weight, idle_switch_scale, memory_cost_scale, "
            "beta_grid_min, beta_grid_max, progress_beta");
  o.keys = {"beta", "memory_cost_scale"};
  EXPECT_EQ(default_fit_estimator(o.keys), EstimatorKind::kRbii2);
  EXPECT_EQ(
      message(o),
      "--params: rbii-2 does not read 'memory_cost_scale'; its fittable parameters: beta, "
      "switch_rate_hz, kappa, window_s, idle_action_weight, idle_switch_scale, progress_beta");
  const LogLossObjective memory = objective_of(logs(3), InferenceConfig{}, EstimatorKind::kMemory);
  o.keys = {"kappa"};
  try {
    (void)fit_parameters_cv(memory, o);
    ADD_FAILURE() << "memory does not read kappa";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--params: memory does not read 'kappa'; its fittable parameters: "
                 "memory_cost_scale");
  }
  o.keys = {"beta", "beta"};
  EXPECT_EQ(message(o), "--params: parameter 'beta' is named twice");
  o.keys = {"beta"};
  o.folds = 1;
  EXPECT_EQ(message(o), "--folds: expected at least 2 folds, got 1");
  o.folds = 4;
  EXPECT_EQ(message(o), "--folds: expected at least as many logs as folds (4), got 3 logs");
}

}  // namespace
}  // namespace telos::models
