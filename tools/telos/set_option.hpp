#pragma once
// The one rule for `--set key.path=value` in every command: each `--set` takes exactly one value
// and may be repeated, so positional arguments may come before or after it.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "telos/scenarios/yaml_node.hpp"

namespace telos::cli {

/// Adds a repeatable `--set` option to `cmd` that stores each value in `*sets`.
/// `what` completes the help text ("override a scenario value").
CLI::Option* add_set_option(CLI::App* cmd, std::vector<std::string>* sets,
                            const std::string& what = "override a scenario value");

/// Parses every `--set` value. Throws `telos::InputError` naming the bad one.
[[nodiscard]] std::vector<scenarios::Override> parse_set_options(
    const std::vector<std::string>& sets);

}  // namespace telos::cli
