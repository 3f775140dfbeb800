#pragma once
// `telos sweep` (command_sweep.cpp), added with the trial-runner factory it runs scenarios with.

#include <CLI/CLI.hpp>

#include "telos/scenarios/trial_runner.hpp"

namespace telos::cli {

/// Adds the `sweep` subcommand to `app`; its sweeps make their runner with `make_runner` (the
/// scenario file and its `--set` overrides in, a runner out). Its callback throws
/// `telos::InputError` for bad input and sets `*exit_code` for any other non-zero outcome.
void add_sweep_command(CLI::App& app, int* exit_code, scenarios::TrialRunnerFactory make_runner);

}  // namespace telos::cli
