// Registers `telos sweep` with the runner of real scenario files (make_trial_runner).
#include "telos/command_registry.hpp"
#include "telos/command_sweep.hpp"

namespace {

const bool sweep_registered = telos::cli::register_command(
    {"sweep", 40, [](CLI::App& app, int* exit_code) {
       telos::cli::add_sweep_command(app, exit_code, telos::scenarios::make_trial_runner);
     }});

}  // namespace
