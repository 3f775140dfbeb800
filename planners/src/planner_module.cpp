#include "telos/planners/planner_module.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <string>
#include <system_error>

#include "telos/core/input_error.hpp"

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

// The directory of the binary holding this code: the program, or a shared object that links the
// planners library (the Python module); the program itself when that does not resolve.
fs::path binary_directory() {
  Dl_info info{};
  std::error_code ec;
  if (::dladdr(reinterpret_cast<void*>(&binary_directory), &info) != 0 &&
      info.dli_fname != nullptr && *info.dli_fname != '\0') {
    const fs::path object = fs::weakly_canonical(info.dli_fname, ec);
    if (!ec && object.has_parent_path()) return object.parent_path();
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// What `search` keeps: the loaded search, or why there is none.
struct Loaded {
  const JointSpaceSearch* search = nullptr;
  std::string error;  // one line: what was tried and what went wrong
};

std::string tried(const std::vector<fs::path>& paths) {
  std::string out;
  for (const fs::path& p : paths) {
    if (!out.empty()) out.append(", ");
    out.append(p.string());
  }
  return out;
}

Loaded load() {
  Loaded out;
  const std::optional<fs::path> path = PlannerModule::locate();
  if (!path) {
    const char* env = std::getenv("TELOS_PLANNER_MODULE");
    out.error = env != nullptr && *env != '\0'
                    ? "planner module: TELOS_PLANNER_MODULE names " + std::string(env) +
                          ", which is not a file"
                    : "planner module: " + std::string(PlannerModule::kFileName) +
                          " not found (tried " + tried(PlannerModule::candidates()) +
                          "); set TELOS_PLANNER_MODULE to its path";
    return out;
  }
  // Never closed: the search lives as long as the process. RTLD_LOCAL keeps OMPL's symbols out
  // of the program's global scope.
  void* handle = ::dlopen(path->c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = ::dlerror();
    out.error = "planner module: cannot load " + path->string() + ": " +
                std::string(why != nullptr ? why : "unknown error");
    return out;
  }
  void* entry = ::dlsym(handle, kPlannerModuleEntryPoint);
  if (entry == nullptr) {
    out.error = "planner module: " + path->string() + " has no entry point " +
                kPlannerModuleEntryPoint + " (a module of another telos build?)";
    return out;
  }
  out.search = reinterpret_cast<PlannerModuleEntryPoint>(entry)();
  if (out.search == nullptr) out.error = "planner module: " + path->string() + " gave no search";
  module_loaded.store(out.search != nullptr);
  return out;
}

}  // namespace

std::vector<fs::path> PlannerModule::candidates() {
  if (const char* env = std::getenv("TELOS_PLANNER_MODULE"); env != nullptr && *env != '\0') {
    return {fs::path(env)};
  }
  const fs::path here = binary_directory();
  std::vector<fs::path> out;
  const auto add = [&out](const fs::path& p) {
    if (!p.empty() && std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  };
  if (!here.empty()) {
    add((here / TELOS_PLANNER_MODULE_RELATIVE_DIR / kFileName).lexically_normal());
    add(here / kFileName);
  }
  add(fs::path(TELOS_PLANNER_MODULE_INSTALL_PATH));
  add(fs::path(TELOS_PLANNER_MODULE_BUILD_PATH));
  return out;
}

std::optional<fs::path> PlannerModule::locate() {
  const std::vector<fs::path> paths = candidates();
  for (const fs::path& p : paths) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  return std::nullopt;
}

bool PlannerModule::loaded() { return module_loaded.load(); }

const JointSpaceSearch& PlannerModule::search() {
  static const Loaded loaded = load();
  if (loaded.search == nullptr) throw InputError(loaded.error);
  return *loaded.search;
}

}  // namespace telos::planners
