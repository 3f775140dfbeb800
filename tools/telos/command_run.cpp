// `telos run SCENARIO [--seed N] [--out DIR] [--set key=value ...] [--device-log] [--timing]`:
// one deterministic trial.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/output_set.hpp"
#include "telos/phase_timeline.hpp"
#include "telos/plan_cache_option.hpp"
#include "telos/scenarios/device_log_recorder.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"
#include "telos/seed_option.hpp"
#include "telos/set_option.hpp"

namespace {

struct RunArgs {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
  bool timing = false;
  bool device_log = false;
};

void run(const RunArgs& args, int* exit_code) {
  telos::cli::PhaseTimeline timeline;
  auto scenario =
      telos::scenarios::load_scenario(args.scenario, telos::cli::parse_set_options(args.sets));
  timeline.mark("scenario-loaded");
  if (args.seed) scenario.trial.seed = *args.seed;
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / scenario.name
                                                     : std::filesystem::path(args.out);
  // Both files appear together at the end; a failure removes what this run started.
  telos::OutputSet outputs;
  outputs.create_directories(out);
  const telos::scenarios::Simulation sim(scenario);
  timeline.mark("plans-ready");
  const auto trace_path = out / "trace.csv";
  telos::scenarios::TrialResult result;
  {
    telos::CsvTraceWriter trace(outputs.stage(trace_path));
    telos::cli::TimedTraceSink timed(&trace, &timeline);
    telos::scenarios::TrialHooks hooks;
    hooks.trace = &timed;
    std::ofstream device_log;
    std::optional<telos::scenarios::DeviceLogRecorder> recorder;
    if (args.device_log) {
      device_log.open(outputs.stage(out / "device_log.csv"));
      recorder.emplace(sim, device_log);
      hooks.after_tick = [&](const auto& ctx) { recorder->record(ctx); };
    }
    auto ctx = sim.make_context(scenario.trial.seed);
    result = sim.run(ctx, scenario.trial.seed, hooks);
    if (args.device_log && !device_log.flush()) {
      throw telos::InputError({(out / "device_log.csv").string()}, "cannot write the device log");
    }
  }
  telos::scenarios::SummaryProvenance provenance;
  provenance.command = telos::cli::command_line();
  provenance.overrides = telos::cli::parse_set_options(args.sets);
  outputs.write(out / "summary.json",
                telos::scenarios::summary_json(scenario, result, TELOS_VERSION, provenance));
  outputs.commit();
  timeline.mark("outputs-written");
  if (args.timing) timeline.print(stderr);
  if (!args.quiet) {
    std::fputs(telos::scenarios::summary_table(scenario, result).c_str(), stdout);
    std::printf("wrote %s and %s\n", trace_path.c_str(), (out / "summary.json").c_str());
  }
  if (result.status.kind == telos::scenarios::TrialStatus::Kind::kFailed) *exit_code = 3;
}

const bool run_registered = telos::cli::register_command(
    {"run", 10, [](CLI::App& app, int* exit_code) {
       auto args = std::make_shared<RunArgs>();
       auto* cmd = app.add_subcommand("run", "run one trial of a scenario");
       cmd->add_option("scenario", args->scenario, "scenario file (YAML)")->required();
       cmd->add_option("--seed", args->seed, "root seed (default: the scenario's trial.seed)")
           ->check(telos::cli::seed_check());
       cmd->add_option("--out", args->out, "output folder (default: out/<scenario name>)");
       telos::cli::add_set_option(cmd, &args->sets);
       cmd->add_flag("--quiet", args->quiet, "print nothing on success");
       cmd->add_flag("--device-log", args->device_log,
                     "also write device_log.csv: the operator's raw device signals per tick, "
                     "replayable with operator.model: device-log");
       telos::cli::add_plan_cache_option(cmd);
       cmd->add_flag("--timing", args->timing,
                     "print on stderr the monotonic timestamps of exec, main, scenario loaded, "
                     "plans ready, first and last tick and outputs written");
       cmd->callback([args, exit_code] { run(*args, exit_code); });
     }});

}  // namespace
