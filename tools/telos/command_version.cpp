// `telos version`: prints the version that summaries and sweep databases record.
#include <cstdio>

#include "telos/command_registry.hpp"

namespace {

const bool version_registered = telos::cli::register_command(
    {"version", 1000, [](CLI::App& app, int* /*exit_code*/) {
       app.add_subcommand("version", "print the telos version")->callback([] {
         std::printf("telos %s\n", TELOS_VERSION);
       });
     }});

}  // namespace
