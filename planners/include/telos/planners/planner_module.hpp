#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "telos/planners/joint_space_search.hpp"

namespace telos::planners {

/// The planner module: the shared object (`telos_ompl_planner.so`) holding the OMPL joint-space
/// search, loaded with `dlopen` (RTLD_NOW | RTLD_LOCAL) the first time a plan is computed, and
/// kept for the process. A program whose plans all come from the plan cache never loads it, so
/// OMPL and the libraries it needs are never mapped.
///
/// Where it is looked for, in order: `$TELOS_PLANNER_MODULE` when set (that file only); else
/// beside the binary holding this code under the installed layout's relative path from `bin/`
/// to `lib/telos/` (`<prefix>/bin/telos` → `<prefix>/lib/telos/`); beside that binary itself (the
/// Python package); the configured install prefix's `lib/telos/` (programs linking the installed
/// libraries); and the build tree's own module (programs run from the build).
class PlannerModule {
 public:
  /// The file name of the module.
  static constexpr const char* kFileName = "telos_ompl_planner.so";

  /// The paths looked at, in order (see the class comment).
  [[nodiscard]] static std::vector<std::filesystem::path> candidates();
  /// The first candidate that exists, or nothing.
  [[nodiscard]] static std::optional<std::filesystem::path> locate();
  /// Whether the module is loaded in this process (it is loaded by `search`, never before).
  [[nodiscard]] static bool loaded();
  /// The module's search, loading the module on the first call (thread-safe).
  /// Throws `telos::InputError` naming the paths tried when no module is found, or the path and
  /// the loader's message when it cannot be loaded or is not a module of this build's interface;
  /// every later call throws the same.
  [[nodiscard]] static const JointSpaceSearch& search();
};

}  // namespace telos::planners
