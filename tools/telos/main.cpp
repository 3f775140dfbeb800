// The telos command-line tool: one binary, one subcommand per job (see command_registry.hpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/phase_timeline.hpp"

int main(int argc, char** argv) {
  telos::cli::mark_main_entered();  // first: `telos run --timing` measures from here
  CLI::App app{"telos: shared-autonomy intent inference for a Kinova MICO arm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", TELOS_VERSION);
  int exit_code = 0;
  telos::cli::set_command_line(argc, argv);
  for (const auto& command : telos::cli::registered_commands()) command.add(app, &exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const telos::InputError& e) {
    std::fprintf(stderr, "telos: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "telos: error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}
