#pragma once
// Subcommands of the telos tool register themselves here, one per command_<name>.cpp:
//
//   const bool registered = telos::cli::register_command({"infer", 20, add_infer_command});
//
// `main` adds them to the CLI in order of `rank` (then name), so `telos --help` is stable.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace telos::cli {

struct CommandEntry {
  std::string name;
  int rank = 100;  ///< position in `telos --help`: lower first
  /// Adds the subcommand to `app`. Its callback throws `telos::InputError` for bad input and
  /// sets `*exit_code` for any other non-zero outcome.
  std::function<void(CLI::App& app, int* exit_code)> add;
};

/// Registers a subcommand; returns true (for use in a namespace-scope initialiser).
bool register_command(CommandEntry entry);
/// Every registered subcommand, sorted by rank then name.
std::vector<CommandEntry> registered_commands();
/// The subcommands `main` adds for a command line whose first argument is `first`: the one it
/// names, alone, when it names one (its options are all that parsing it needs, and building
/// every command's options costs more than the rest of a short run's start-up); else every
/// subcommand, in the order of `registered_commands` (for `telos --help`, `--version` and the
/// one-line error naming an unknown command).
std::vector<CommandEntry> commands_for(std::string_view first);

/// Records the command line `main` received (the program as `telos`, then `argv[1..]`), for the
/// provenance of the summaries commands write.
void set_command_line(int argc, const char* const* argv);
/// The command line recorded by `set_command_line`, one argument per entry.
const std::vector<std::string>& command_line();

}  // namespace telos::cli
