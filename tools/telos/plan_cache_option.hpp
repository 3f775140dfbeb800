#pragma once

#include <CLI/CLI.hpp>

#include "telos/planners/plan_store.hpp"

namespace telos::cli {

/// Adds `--no-plan-cache` to `cmd`: reference plans are neither read from nor written to the
/// on-disk plan cache, in this process and the processes it starts.
inline CLI::Option* add_plan_cache_option(CLI::App* cmd) {
  return cmd->add_flag_callback(
      "--no-plan-cache", [] { planners::PlanStore::disable_for_process(); },
      "plan every reference afresh: do not read or write the on-disk plan cache "
      "($TELOS_PLAN_CACHE, else $XDG_CACHE_HOME/telos/plans, else ~/.cache/telos/plans)");
}

}  // namespace telos::cli
