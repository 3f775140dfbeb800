// Paths into the source tree for tests: ctest sets TELOS_SOURCE_DIR (cmake/TelosHelpers.cmake);
// without it, the working directory stands for the source tree.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace telos::test {

/// The project's source directory.
inline std::filesystem::path source_dir() {
  const char* dir = std::getenv("TELOS_SOURCE_DIR");
  return dir != nullptr ? std::filesystem::path(dir) : std::filesystem::path(".");
}

/// The path of a file in scenarios/paper/, e.g. paper_scenario("task2-joystick.yaml").
inline std::string paper_scenario(const std::string& name) {
  return (source_dir() / "scenarios" / "paper" / name).string();
}

}  // namespace telos::test
