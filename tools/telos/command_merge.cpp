// `telos merge OUT.db IN.db...`: joins the databases of a sharded sweep (`telos sweep --shard
// K/N`) into one, refusing shards of different sweeps and reporting missing or duplicate
// trials. See docs/distributed.md.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/sweep_merge.hpp"

namespace {

namespace ts = telos::scenarios;

struct MergeArgs {
  std::string output;
  std::vector<std::string> inputs;
  bool allow_incomplete = false;
};

void run(const MergeArgs& args, int* exit_code) {
  if (args.inputs.empty()) {
    throw telos::InputError({"telos merge"}, "expected OUT.db and at least one IN.db");
  }
  const std::vector<std::filesystem::path> inputs(args.inputs.begin(), args.inputs.end());
  ts::MergeOptions options;
  options.allow_incomplete = args.allow_incomplete;
  options.version = TELOS_VERSION;
  const auto report = ts::merge_databases(args.output, inputs, options);
  std::printf("sweep %s: %zu trials merged from %zu inputs, %zu already in %s, %zu of %zu stored\n",
              report.id.c_str(), report.written, inputs.size(), report.already_in_output,
              args.output.c_str(), report.total - report.missing.size(), report.total);
  if (!report.missing.empty()) {
    std::fprintf(stderr, "telos merge: incomplete: %zu of %zu trials are in no input (%s)\n",
                 report.missing.size(), report.total,
                 ts::describe_trial_keys(report.missing).c_str());
  }
  *exit_code = 0;
}

void add_merge_command(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge", "Join the shard databases of one sweep (telos sweep --shard K/N) into one");
  cmd->add_option("output", args->output, "the merged database (created when absent)")->required();
  cmd->add_option("inputs", args->inputs, "the shard databases")->required();
  cmd->add_flag("--allow-incomplete", args->allow_incomplete,
                "merge even when some trials are in no input (they are listed on stderr)");
  cmd->callback([args, exit_code] { run(*args, exit_code); });
}

const bool merge_registered = telos::cli::register_command({"merge", 45, add_merge_command});

}  // namespace
