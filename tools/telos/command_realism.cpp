// `telos realism --goals GOALS.yaml LOG.csv... --scenario SCENARIO [--trials N] [--seed S]
// [--set key=value ...] --out DIR`: how people drive against how a simulated operator drives
// (docs/realism.md).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/scenarios/realism_report.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

namespace {

struct RealismArgs {
  std::string goals;
  std::vector<std::string> logs;
  std::string scenario;
  std::vector<std::string> sets;
  std::size_t trials = 50;
  std::uint64_t seed = 1;
  std::string out;
};

void run_realism_command(const RealismArgs& args) {
  telos::scenarios::RealismRequest request;
  request.goals_file = args.goals;
  for (const auto& log : args.logs) request.logs.emplace_back(log);
  request.scenario = args.scenario;
  request.overrides = telos::cli::parse_set_options(args.sets);
  request.trials = args.trials;
  request.seed = args.seed;
  const auto start = std::chrono::steady_clock::now();
  const auto report = telos::scenarios::run_realism(request);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::filesystem::path out(args.out);
  telos::OutputSet outputs;
  outputs.create_directories(out);
  outputs.write(out / "distances.csv", telos::scenarios::realism_distances_csv(report));
  outputs.write(out / "arrivals.csv", telos::scenarios::realism_arrivals_csv(report));
  outputs.write(out / "samples.csv", telos::scenarios::realism_samples_csv(report));
  outputs.write(out / "angle_progress.csv", telos::scenarios::realism_progress_csv(report));
  outputs.commit();
  std::printf("%-24s %8s %8s %10s %10s\n", "statistic", "KS", "W1", "LOPO KS", "LOPO max");
  for (const auto& d : report.distances) {
    std::printf("%-24s %8.3f %8.4f %10.3f %10.3f\n",
                std::string(telos::scenarios::realism_statistic_name(d.statistic)).c_str(), d.ks,
                d.w1, d.lopo_ks_mean, d.lopo_ks_max);
  }
  const auto& rec = report.recorded;
  std::printf(
      "arrived at the goal: recorded %zu of %zu reaches (%.0f %%, a row within %.3f m), "
      "simulated %zu of %zu trials (%.0f %%, goal reached within the time limit)\n",
      rec.arrived, rec.reaches,
      rec.reaches > 0 ? 100.0 * static_cast<double>(rec.arrived) / static_cast<double>(rec.reaches)
                      : 0.0,
      telos::scenarios::kArrivalRadius, report.simulated_reached, args.trials,
      100.0 * static_cast<double>(report.simulated_reached) / static_cast<double>(args.trials));
  std::printf("%zu logs of %zu participants, %zu simulated trials, %.1f s\n", args.logs.size(),
              report.participants.size(), args.trials, seconds);
}

const bool realism_registered = telos::cli::register_command(
    {"realism", 75, [](CLI::App& app, int* exit_code) {
       auto args = std::make_shared<RealismArgs>();
       auto* cmd = app.add_subcommand(
           "realism", "compare recorded teleoperation with simulated trials of a scenario");
       cmd->add_option("--goals", args->goals, "the logs' goal file (YAML)")->required();
       cmd->add_option("logs", args->logs, "labelled command logs (telos infer format)")
           ->required();
       cmd->add_option("--scenario", args->scenario, "the simulated layout")->required();
       cmd->add_option("--trials", args->trials, "simulated trials (default 50)");
       cmd->add_option("--seed", args->seed, "first trial seed (default 1)")
           ->check(telos::cli::seed_check());
       telos::cli::add_set_option(cmd, &args->sets, "override a value of the scenario");
       cmd->add_option("--out", args->out, "output folder")->required();
       cmd->callback([args, exit_code] {
         (void)exit_code;
         run_realism_command(*args);
       });
     }});

}  // namespace
