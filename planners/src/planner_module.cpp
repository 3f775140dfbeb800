#include "telos/planners/planner_module.hpp"

#include <atomic>
#include <string>

#include "telos/core/input_error.hpp"
#include "telos/core/shared_module.hpp"

#ifndef TELOS_PLANNER_MODULE_RELATIVE_DIR
#error "TELOS_PLANNER_MODULE_RELATIVE_DIR must be defined by the build"
#endif
#ifndef TELOS_PLANNER_MODULE_INSTALL_PATH
#error "TELOS_PLANNER_MODULE_INSTALL_PATH must be defined by the build"
#endif
#ifndef TELOS_PLANNER_MODULE_BUILD_PATH
#error "TELOS_PLANNER_MODULE_BUILD_PATH must be defined by the build"
#endif

namespace telos::planners {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> module_loaded{false};

SharedModuleSpec spec() {
  SharedModuleSpec s;
  s.what = "planner module";
  s.environment = "TELOS_PLANNER_MODULE";
  s.file_name = PlannerModule::kFileName;
  s.entry_point = kPlannerModuleEntryPoint;
  s.relative_dir = TELOS_PLANNER_MODULE_RELATIVE_DIR;
  s.install_path = TELOS_PLANNER_MODULE_INSTALL_PATH;
  s.build_path = TELOS_PLANNER_MODULE_BUILD_PATH;
  return s;
}

// What `search` keeps: the loaded search, or why there is none.
struct Loaded {
  const JointSpaceSearch* search = nullptr;
  std::string error;  // one line: what was tried and what went wrong
};

Loaded load() {
  Loaded out;
  const SharedModuleEntry e = open_shared_module(spec());
  if (e.entry == nullptr) {
    out.error = e.error;
    return out;
  }
  out.search = reinterpret_cast<PlannerModuleEntryPoint>(e.entry)();
  if (out.search == nullptr) out.error = "planner module: " + e.path.string() + " gave no search";
  module_loaded.store(out.search != nullptr);
  return out;
}

}  // namespace

std::vector<fs::path> PlannerModule::candidates() { return shared_module_candidates(spec()); }

std::optional<fs::path> PlannerModule::locate() { return locate_shared_module(spec()); }

bool PlannerModule::loaded() { return module_loaded.load(); }

const JointSpaceSearch& PlannerModule::search() {
  static const Loaded loaded = load();
  if (loaded.search == nullptr) throw InputError(loaded.error);
  return *loaded.search;
}

}  // namespace telos::planners
