#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace telos {

/// Where one of the build's modules (a shared object opened with `dlopen` on first use) is
/// looked for, and what it must export.
struct SharedModuleSpec {
  std::string_view what;         ///< what it is, the errors' prefix ("planner module")
  const char* environment = "";  ///< the variable that names its file ("TELOS_PLANNER_MODULE")
  const char* file_name = "";    ///< its file name ("telos_ompl_planner.so")
  const char* entry_point = "";  ///< the C-linkage function it exports
  /// From the directory of the binary holding this code to the modules' directory (`../lib/telos`
  /// from `bin/`, the same in the build tree from `tools/`).
  std::string_view relative_dir;
  std::string_view install_path;  ///< its file under the configured install prefix
  std::string_view build_path;    ///< its file in the build tree
};

/// The paths `spec`'s module is looked for at, in order: `$environment` when set (that file
/// only); else beside the binary holding this code under `relative_dir`; beside that binary
/// itself (the Python package); `install_path`; `build_path`. No duplicates.
[[nodiscard]] std::vector<std::filesystem::path> shared_module_candidates(
    const SharedModuleSpec& spec);

/// The first candidate that is a file, or nothing.
[[nodiscard]] std::optional<std::filesystem::path> locate_shared_module(
    const SharedModuleSpec& spec);

/// A module opened: its entry point, or why there is none.
struct SharedModuleEntry {
  void* entry = nullptr;
  std::filesystem::path path;  ///< the file opened (empty when none was found)
  std::string error;           ///< one line: what was tried and what went wrong
};

/// Opens `spec`'s module (`RTLD_NOW | RTLD_LOCAL`, never closed: it lives as long as the process,
/// and its libraries' symbols stay out of the program's global scope) and finds its entry point.
/// Never throws: a missing file, a file the loader refuses or one without the entry point (a
/// module of another build) is a one-line `error` naming the paths tried or the path.
[[nodiscard]] SharedModuleEntry open_shared_module(const SharedModuleSpec& spec);

}  // namespace telos
