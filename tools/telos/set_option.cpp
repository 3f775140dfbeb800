#include "telos/set_option.hpp"

namespace telos::cli {

CLI::Option* add_set_option(CLI::App* cmd, std::vector<std::string>* sets,
                            const std::string& what) {
  // One value per `--set`: without this a vector option swallows every argument after it,
  // the positional scenario included.
  return cmd->add_option("--set", *sets, what + ": key.path=value (repeatable)")
      ->allow_extra_args(false)
      ->type_name("KEY=VALUE");
}

std::vector<scenarios::Override> parse_set_options(const std::vector<std::string>& sets) {
  std::vector<scenarios::Override> overrides;
  overrides.reserve(sets.size());
  for (const auto& s : sets) overrides.push_back(scenarios::parse_override(s, "--set"));
  return overrides;
}

}  // namespace telos::cli
