// `telos run SCENARIO [--seed N] [--out DIR] [--set key=value ...]`: one deterministic trial.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"
#include "telos/set_option.hpp"

namespace {

struct RunArgs {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string out;
  std::vector<std::string> sets;
  bool quiet = false;
};

void run(const RunArgs& args, int* exit_code) {
  auto scenario =
      telos::scenarios::load_scenario(args.scenario, telos::cli::parse_set_options(args.sets));
  if (args.seed) scenario.trial.seed = *args.seed;
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out") / scenario.name
                                                     : std::filesystem::path(args.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec)
    throw telos::InputError({out.string()}, "cannot create the output folder: " + ec.message());

  const telos::scenarios::Simulation sim(scenario);
  const auto trace_path = out / "trace.csv";
  const auto trace_tmp = out / "trace.csv.tmp";
  telos::scenarios::TrialResult result;
  {
    telos::CsvTraceWriter trace(trace_tmp);
    result = sim.run(scenario.trial.seed, &trace);
  }
  std::filesystem::rename(trace_tmp, trace_path, ec);
  if (ec)
    throw telos::InputError({trace_path.string()}, "cannot rename into place: " + ec.message());
  telos::scenarios::SummaryProvenance provenance;
  provenance.command = telos::cli::command_line();
  provenance.overrides = telos::cli::parse_set_options(args.sets);
  telos::scenarios::write_file_atomically(
      out / "summary.json",
      telos::scenarios::summary_json(scenario, result, TELOS_VERSION, provenance));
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
       cmd->add_option("--seed", args->seed, "root seed (default: the scenario's trial.seed)");
       cmd->add_option("--out", args->out, "output folder (default: out/<scenario name>)");
       telos::cli::add_set_option(cmd, &args->sets);
       cmd->add_flag("--quiet", args->quiet, "print nothing on success");
       cmd->callback([args, exit_code] { run(*args, exit_code); });
     }});

}  // namespace
