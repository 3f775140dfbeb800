#pragma once
// Shared by `telos infer`, `telos fit-beta` and `telos fit`: writing output files atomically and
// printing numbers.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/operator/control_mode.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::cli {

/// Writes `content` to a temporary file beside `path` and renames it onto `path`. Throws
/// `telos::InputError` naming `path` when it cannot be written (the temporary is removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The shortest text that reads back as `x`.
[[nodiscard]] std::string format_number(double x);

}  // namespace telos::cli
