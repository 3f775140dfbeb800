// The telos command-line tool: one binary, one subcommand per job.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "telos/core/input_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"telos: shared-autonomy intent inference for a Kinova MICO arm"};
  app.require_subcommand(1);
  app.set_version_flag("--version", TELOS_VERSION);

  auto* version = app.add_subcommand("version", "print the telos version");
  version->callback([] { std::printf("telos %s\n", TELOS_VERSION); });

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
  return 0;
}
