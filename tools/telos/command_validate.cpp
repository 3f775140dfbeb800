// `telos validate FILE... [--set key=value ...] [--plan]`: checks scenario files without running
// (and study files, docs/study.md, with every scenario they name).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/input_file.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/scenario_operator.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/set_option.hpp"

namespace {

struct ValidateArgs {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  bool plan = false;
};

void validate(const ValidateArgs& args, int* exit_code) {
  const auto overrides = telos::cli::parse_set_options(args.sets);
  int bad = 0;
  for (const auto& file : args.files) {
    try {
      // Read once, so a pipe (/dev/stdin) works like a file.
      const std::string text = telos::read_input_file(file, telos::kMaxConfigFileBytes);
      const auto plain = telos::scenarios::YamlNode::load_string(text, file);
      if (telos::scenarios::is_study(plain)) {
        // A study file (docs/study.md): the study and every scenario it names.
        const auto plan = telos::scenarios::plan_study(telos::scenarios::read_study(plain, file));
        std::printf("ok %s (study: %zu subjects, %zu trials)\n", file.c_str(), plan.subjects.size(),
                    plan.trials.size());
        continue;
      }
      auto scenario = telos::scenarios::read_scenario(
          telos::scenarios::YamlNode::load_string(text, file, overrides));
      if (args.plan) {
        const telos::scenarios::Simulation sim(std::move(scenario));
      } else if (!scenario.operator_log.empty()) {
        (void)telos::scenarios::make_scenario_operator(scenario);  // reads and checks the log
      }
      std::printf("ok %s\n", file.c_str());
    } catch (const telos::InputError& e) {
      std::fprintf(stderr, "telos: %s\n", e.what());
      ++bad;
    }
  }
  if (bad > 0) *exit_code = 2;
}

const bool validate_registered = telos::cli::register_command(
    {"validate", 15, [](CLI::App& app, int* exit_code) {
       auto args = std::make_shared<ValidateArgs>();
       auto* cmd = app.add_subcommand("validate", "check scenario files without running them");
       cmd->add_option("files", args->files, "scenario files (YAML)")->required();
       telos::cli::add_set_option(cmd, &args->sets, "override a value in every file");
       cmd->add_flag("--plan", args->plan, "also plan every goal's reference");
       cmd->callback([args, exit_code] { validate(*args, exit_code); });
     }});

}  // namespace
