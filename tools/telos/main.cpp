// The telos command-line tool: one binary, one subcommand per job (see command_registry.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/phase_timeline.hpp"
#include "telos/startup_heap.hpp"

namespace {

// The names of every subcommand, comma-separated, for "expected one of".
std::string command_names(CLI::App& app) {
  std::string names;
  for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (!names.empty()) names += ", ";
    names += sub->get_name();
  }
  return names;
}

// The command line's first word names no subcommand (and is not an option): one line naming it.
bool unknown_command(CLI::App& app, int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "telos: a command is required; expected one of: %s\n",
                 command_names(app).c_str());
    return true;
  }
  const std::string_view first = argv[1];
  if (first.starts_with('-')) return false;
  for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    if (sub->check_name(std::string(first))) return false;
  }
  std::fprintf(stderr, "telos: unknown command '%s'; expected one of: %s\n", argv[1],
               command_names(app).c_str());
  return true;
}

// A CLI11 usage error as one line "telos: <what> (see telos <command> --help)", exit code 2 (help
// and --version keep CLI11's own output and exit code 0).
int usage_error(CLI::App& app, const CLI::ParseError& e) {
  if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);
  std::string where = "telos";
  for (const auto* sub : app.get_subcommands()) where += " " + sub->get_name();
  std::string what = e.what();
  for (char& c : what) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  std::fprintf(stderr, "telos: %s (see %s --help)\n", what.c_str(), where.c_str());
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  telos::cli::mark_main_entered();  // first: `telos run --timing` measures from here
  // A trial process: what it allocates before its first tick goes on one huge page.
  if (argc >= 2 && std::string_view(argv[1]) == "run") {
    static_cast<void>(telos::cli::place_heap_on_huge_page());
  }
  CLI::App app{"telos: shared-autonomy intent inference for a Kinova MICO arm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", TELOS_VERSION);
  int exit_code = 0;
  telos::cli::set_command_line(argc, argv);
  // Only the command named is built: its options are all that parsing it needs.
  for (const auto& command : telos::cli::commands_for(argc >= 2 ? argv[1] : "")) {
    command.add(app, &exit_code);
  }
  if (unknown_command(app, argc, argv)) return 2;

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return usage_error(app, e);
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "telos: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "telos: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
