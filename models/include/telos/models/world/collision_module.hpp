#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "telos/models/world/collision_narrowphase.hpp"

namespace telos::models {

/// The collision module: the shared object (`telos_collision_fcl.so`) holding FCL's narrowphase
/// (`CollisionNarrowphase`), loaded with `dlopen` (RTLD_NOW | RTLD_LOCAL) on first use and kept
/// for the process, as the planner module is. A program that never needs an exact collision
/// answer never maps FCL, libccd or octomap; one that will simulate starts loading it early on a
/// background thread (`preload`), so that its first ticks need not wait. Loading has no effect
/// on any result.
///
/// Where it is looked for, in order: `$TELOS_COLLISION_MODULE` when set (that file only); else
/// beside the binary holding this code under the installed layout's relative path from `bin/`
/// to `lib/telos/` (`<prefix>/bin/telos` → `<prefix>/lib/telos/`); beside that binary itself (the
/// Python package); the configured install prefix's `lib/telos/`; and the build tree's own module.
class CollisionModule {
 public:
  /// The file name of the module.
  static constexpr const char* kFileName = "telos_collision_fcl.so";

  /// The paths looked at, in order (see the class comment).
  [[nodiscard]] static std::vector<std::filesystem::path> candidates();
  /// The first candidate that exists, or nothing.
  [[nodiscard]] static std::optional<std::filesystem::path> locate();
  /// Starts loading the module on a background thread, once per process, and returns at once.
  /// Errors are kept for `narrowphase` to throw.
  static void preload();
  /// Whether the module is loaded in this process (never blocks).
  [[nodiscard]] static bool loaded();
  /// The module's narrowphase when it is loaded, else null (never blocks, never loads).
  [[nodiscard]] static const CollisionNarrowphase* ready();
  /// The module's narrowphase, loading it first or waiting for `preload` to finish (thread-safe).
  /// Throws `telos::InputError` naming the paths tried when no module is found, or the path and
  /// the loader's message when it cannot be loaded or is not a module of this build's interface;
  /// every later call throws the same.
  [[nodiscard]] static const CollisionNarrowphase& narrowphase();
};

}  // namespace telos::models
