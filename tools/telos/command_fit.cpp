// `telos fit`: several parameters of an estimator (RBII-2 by default) personalised to a user's
// labelled logs by K-fold cross-validation.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/models/inference/parameter_fit.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/scenarios/action_evidence.hpp"
#include "telos/scenarios/fit_file.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

namespace telos::cli {
namespace {

struct FitCommandOptions {
  std::string goals;
  std::vector<std::string> logs;
  std::vector<std::string> params;
  std::string estimator;
  std::string loss = "mean";
  std::size_t folds = 5;
  std::uint64_t seed = 1;
  std::string out;
  std::vector<std::string> overrides;
};

std::string flags_text(const models::ParameterDiagnosis& d) {
  std::string s;
  if (d.at_lower_bound) s += "at-lower-bound ";
  if (d.at_upper_bound) s += "at-upper-bound ";
  if (d.flat) s += "flat ";
  if (s.empty()) return "-";
  s.pop_back();
  return s;
}

void print_fit(const models::CrossValidatedFit& fit, const models::LogLossObjective& objective,
               const FitCommandOptions& o) {
  std::printf("%s fitted to %zu logs (%zu steps), %zu folds, seed %llu, %d evaluations\n",
              std::string(models::estimator_name(fit.estimator)).c_str(), objective.log_count(),
              objective.step_count(), o.folds, static_cast<unsigned long long>(o.seed),
              fit.evaluations);
  if (objective.aggregate() != models::LossAggregate::kMean) {
    std::printf("every loss below is the %s over logs of each log's mean log-loss\n",
                std::string(models::loss_aggregate_name(objective.aggregate())).c_str());
  }
  std::printf("%-16s %12s %12s %18s  %s\n", "parameter", "fitted", "default", "range", "flags");
  for (std::size_t i = 0; i < fit.keys.size(); ++i) {
    const auto p = *models::find_fit_parameter(fit.keys[i]);
    const std::string range = "[" + format_double(p.lo) + ", " + format_double(p.hi) + "]";
    std::printf("%-16s %12.6g %12.6g %18s  %s\n", fit.keys[i].c_str(), fit.fit.values[i],
                models::fit_parameter_value(objective.base(), fit.keys[i]), range.c_str(),
                flags_text(fit.diagnosis[i]).c_str());
  }
  std::printf("mean log-loss on all logs: fitted %.4f, defaults %.4f\n", fit.fit.loss,
              fit.loss_at_base);
  std::printf("%-5s %9s %15s %12s", "fold", "held-out", "held-out loss", "at defaults");
  for (const auto& k : fit.keys) std::printf(" %14s", k.c_str());
  std::printf("\n");
  for (std::size_t k = 0; k < fit.folds.size(); ++k) {
    const auto& f = fit.folds[k];
    std::printf("%-5zu %9zu %15.4f %12.4f", k + 1, f.held_out.size(), f.held_out_loss,
                f.held_out_loss_at_base);
    for (const double v : f.fit.values) std::printf(" %14.6g", v);
    std::printf("\n");
  }
  std::printf("mean held-out log-loss: fitted %.4f, defaults %.4f\n", fit.mean_held_out_loss,
              fit.mean_held_out_loss_at_base);
}

std::vector<std::string> split_keys(const std::vector<std::string>& items) {
  std::vector<std::string> keys;
  for (const auto& item : items) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = item.find(',', start);
      keys.push_back(item.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return keys;
}

models::EstimatorKind fit_estimator(const std::string& name, std::span<const std::string> keys) {
  if (name.empty()) return models::default_fit_estimator(keys);
  const auto kind = models::parse_estimator(name);
  if (!kind || *kind == models::EstimatorKind::kAmnesic) {
    throw InputError(InputLocation("--estimator"),
                     "expected memory, rbii-1, rbii-2 or rbii-2-adaptive, got '" + name + "'");
  }
  return *kind;
}

void run_fit(const FitCommandOptions& o) {
  const auto gf = scenarios::load_goal_file(o.goals, o.overrides);
  models::CrossValidationOptions cv;
  cv.keys = split_keys(o.params);
  const models::EstimatorKind estimator = fit_estimator(o.estimator, cv.keys);
  models::LogLossObjective objective(gf.config, gf.goals.size(), estimator);
  const auto aggregate = models::parse_loss_aggregate(o.loss);
  if (!aggregate) {
    throw InputError(InputLocation("--loss"), "expected mean or median, got '" + o.loss + "'");
  }
  objective.set_aggregate(*aggregate);
  scenarios::ActionEvidence evidence;
  for (const auto& path : o.logs) {
    auto log = models::read_labelled_log(path, gf.goals, gf.config.subspace, "fitting");
    evidence.add(log.features);
    objective.add_log(std::move(log.features), std::move(log.true_goals));
  }
  if (std::find(cv.keys.begin(), cv.keys.end(), "beta") != cv.keys.end()) {
    evidence.require_identifiable(o.logs);
  }
  cv.folds = o.folds;
  cv.seed = o.seed;
  const auto fit = models::fit_parameters_cv(objective, cv);
  if (!o.out.empty()) {
    const scenarios::FitProvenance provenance{TELOS_VERSION, o.goals, o.logs, o.seed};
    write_file_atomically(o.out, scenarios::fit_file_json(fit, provenance));
  }
  print_fit(fit, objective, o);
}

void add_fit(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<FitCommandOptions>();
  auto* cmd = app.add_subcommand(
      "fit", "fit an estimator's parameters to labelled logs by K-fold cross-validation");
  cmd->add_option("--goals", options->goals, "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("logs", options->logs, "labelled teleoperation logs (CSV with a goal column)")
      ->required();
  cmd->add_option("--params", options->params,
                  "parameters to fit, comma-separated: beta, switch_rate_hz, kappa, window_s, "
                  "idle_action_weight, idle_switch_scale, memory_cost_scale, beta_grid_min, "
                  "beta_grid_max, progress_beta")
      ->required()
      ->allow_extra_args(false);
  cmd->add_option("--estimator", options->estimator,
                  "the estimator whose held-out log-loss is minimised: memory, rbii-1, rbii-2 or "
                  "rbii-2-adaptive (default rbii-2; memory when only memory_cost_scale is named)");
  cmd->add_option("--loss", options->loss,
                  "how the logs' log-losses combine: mean (default) or median");
  cmd->add_option("--folds", options->folds, "number of cross-validation folds K (default 5)");
  cmd->add_option("--seed", options->seed, "seed of the annealing (default 1)")
      ->check(telos::cli::seed_check());
  cmd->add_option("--out", options->out,
                  "write the fit here (JSON; telos infer --params reads it)");
  telos::cli::add_set_option(cmd, &options->overrides, "override a goal-file value");
  cmd->callback([options] { run_fit(*options); });
}

const bool fit_registered = register_command({"fit", 22, add_fit});

}  // namespace
}  // namespace telos::cli
