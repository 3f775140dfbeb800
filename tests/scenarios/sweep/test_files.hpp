#pragma once
// Scratch files for the sweep tests: a fresh directory per test, removed afterwards.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace telos::scenarios::testing {

/// A fresh, empty directory named after the running test, under the system temp directory.
inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("telos_sweep_") + info->test_suite_name() + "_" + info->name();
  for (auto& c : name) {
    if (c == '/') c = '_';
  }
  const auto dir = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace telos::scenarios::testing
