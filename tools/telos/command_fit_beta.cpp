// `telos fit-beta`: a user's rationality index β* from their labelled logs (SPEC §8).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_infer.hpp"
#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/inference_input.hpp"
#include "telos/models/inference/step_features.hpp"

namespace telos::cli {
namespace {

struct FitOptions {
  std::string goals;
  std::vector<std::string> logs;
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;
};

void run_fit_beta(const FitOptions& o) {
  const GoalFile gf = load_goal_file(o.goals, o.overrides);
  const std::size_t n = gf.goals.size();
  models::BetaObjective objective(gf.config, n);
  models::StepFeatures features;
  std::vector<Twist> autonomy(n);
  for (const auto& path : o.logs) {
    const TeleopLog log = read_teleop_log(path, gf.goals);
    if (!log.has_goal) {
      throw InputError(InputLocation(log.file, 1),
                       "expected a 'goal' column: fitting β needs the true goal of every row");
    }
    models::PotentialFieldConfig field;
    field.rotation = log.has_orientation;
    objective.begin_trajectory();
    for (const LogRow& row : log.rows) {
      models::potential_field_twists(row.pose, gf.goals, {}, field, autonomy);
      models::InferenceInput in;
      in.time_s = row.t;
      in.end_effector = row.pose;
      in.user_twist = row.user_twist;
      in.mode = row.mode;
      in.autonomy_twists = autonomy;
      in.goals = gf.goals;
      models::compute_step_features(in, gf.config.subspace, &features);
      objective.add_step(features, *row.goal);
    }
  }
  RandomStream rng = RandomStream::derive(o.seed, "fit-beta", 0);
  const models::AnnealingOptions annealing;
  const auto fit = models::fit_beta_annealing(objective, annealing, rng);
  const double at_default = objective.mean_log_loss(gf.config.beta);
  std::printf(
      "beta* = %s  mean log-loss %s  (simulated annealing over [%s, %s], seed %llu, "
      "%d evaluations, %zu logs, %zu steps)\n",
      format_number(fit.beta).c_str(), format_number(fit.mean_log_loss).c_str(),
      format_number(annealing.beta_min).c_str(), format_number(annealing.beta_max).c_str(),
      static_cast<unsigned long long>(o.seed), fit.evaluations, objective.trajectory_count(),
      objective.step_count());
  std::printf("beta  = %s  mean log-loss %s  (the configured beta, for comparison)\n",
              format_number(gf.config.beta).c_str(), format_number(at_default).c_str());
}

void add_fit_beta(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<FitOptions>();
  auto* cmd = app.add_subcommand(
      "fit-beta", "fit RBII-2's rationality index beta to labelled teleoperation logs");
  cmd->add_option("--goals", options->goals, "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("logs", options->logs, "labelled teleoperation logs (CSV with a goal column)")
      ->required();
  cmd->add_option("--seed", options->seed, "seed of the annealing (default 1)");
  cmd->add_option("--set", options->overrides, "override a goal-file value: key.path=value")
      ->allow_extra_args(false);
  cmd->callback([options] { run_fit_beta(*options); });
}

const bool fit_beta_registered = register_command({"fit-beta", 21, add_fit_beta});

}  // namespace
}  // namespace telos::cli
