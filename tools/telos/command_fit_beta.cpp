// `telos fit-beta`: a user's rationality index β* from their labelled logs (docs/model.md); the
// one-parameter case of `telos fit`, kept with its own output.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/models/inference/range_ends.hpp"
#include "telos/models/inference/teleop_log.hpp"
#include "telos/scenarios/action_evidence.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

namespace telos::cli {
namespace {

struct FitOptions {
  std::string goals;
  std::vector<std::string> logs;
  std::uint64_t seed = 1;
  std::vector<std::string> overrides;
};

void run_fit_beta(const FitOptions& o) {
  const auto gf = scenarios::load_goal_file(o.goals, o.overrides);
  models::BetaObjective objective(gf.config, gf.goals.size());
  scenarios::ActionEvidence evidence;
  for (const auto& path : o.logs) {
    const auto log = models::read_labelled_log(path, gf.goals, gf.config.subspace, "fitting β");
    evidence.add(log.features);
    objective.begin_trajectory();
    for (std::size_t i = 0; i < log.features.size(); ++i) {
      objective.add_step(log.features[i], log.true_goals[i]);
    }
  }
  evidence.require_identifiable(o.logs);
  RandomStream rng = RandomStream::derive(o.seed, "fit-beta", 0);
  const models::AnnealingOptions annealing;
  const auto fit = models::fit_beta_annealing(objective, annealing, rng);
  const double at_default = objective.mean_log_loss(gf.config.beta);
  std::printf(
      "beta* = %s  mean log-loss %s  (simulated annealing over [%s, %s], seed %llu, "
      "%d evaluations, %zu logs, %zu steps)\n",
      format_double(fit.beta).c_str(), format_double(fit.mean_log_loss).c_str(),
      format_double(annealing.beta_min).c_str(), format_double(annealing.beta_max).c_str(),
      static_cast<unsigned long long>(o.seed), fit.evaluations, objective.trajectory_count(),
      objective.step_count());
  std::printf("beta  = %s  mean log-loss %s  (the configured beta, for comparison)\n",
              format_double(gf.config.beta).c_str(), format_double(at_default).c_str());
  const models::RangeEnds ends =
      models::range_ends(fit.beta, annealing.beta_min, annealing.beta_max);
  if (ends.at_lower || ends.at_upper) {
    std::printf(
        "beta* is at the %s end of the search range (within 1%% of its width): the range, "
        "not the logs, bounds it\n",
        ends.at_lower ? "lower" : "upper");
  }
}

void add_fit_beta(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<FitOptions>();
  auto* cmd = app.add_subcommand(
      "fit-beta", "fit RBII-2's rationality index beta to labelled teleoperation logs");
  cmd->add_option("--goals", options->goals, "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("logs", options->logs, "labelled teleoperation logs (CSV with a goal column)")
      ->required();
  cmd->add_option("--seed", options->seed, "seed of the annealing (default 1)")
      ->check(telos::cli::seed_check());
  telos::cli::add_set_option(cmd, &options->overrides, "override a goal-file value");
  cmd->callback([options] { run_fit_beta(*options); });
}

const bool fit_beta_registered = register_command({"fit-beta", 21, add_fit_beta});

}  // namespace
}  // namespace telos::cli
