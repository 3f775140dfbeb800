#pragma once
// Shared by `telos infer` and `telos fit-beta`: the goal file, the teleoperation log (CSV) and
// writing output files atomically.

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

/// The `goals` and `inference` sections of a goal file (or a full scenario file: its other
/// top-level sections are left to the scenario loader).
struct GoalFile {
  std::vector<models::Goal> goals;
  models::InferenceConfig config;
};

/// Reads `path` with `--set` overrides ("key.path=value"). Throws `telos::InputError` with
/// file:line:column for every problem, including a configuration invalid for the goal count.
[[nodiscard]] GoalFile load_goal_file(const std::filesystem::path& path,
                                      const std::vector<std::string>& overrides);

/// One row of a teleoperation log.
struct LogRow {
  int line = 0;    ///< 1-based line in the file
  double t = 0.0;  ///< s
  Pose pose;       ///< identity orientation without orientation columns
  Twist user_twist = Twist::Zero();
  models::ControlMode mode = models::ControlMode::kFull;
  std::optional<std::size_t> goal;  ///< the true goal, when the log has a `goal` column
};

/// A teleoperation log: header `t,x,y,z[,qw,qx,qy,qz],vx,vy,vz[,wx,wy,wz][,mode][,goal]` in any
/// order, one row per inference step, times strictly increasing.
struct TeleopLog {
  std::string file;
  bool has_orientation = false;
  bool has_angular = false;
  bool has_mode = false;
  bool has_goal = false;
  std::vector<LogRow> rows;
};

/// Reads and checks the log at `path` against `goals`. Throws `telos::InputError`
/// "file:line: what was expected" for a missing or unknown column, a non-number, NaN or Inf, time
/// not increasing, an unknown mode or goal name, a wrong field count, or an empty file.
[[nodiscard]] TeleopLog read_teleop_log(const std::filesystem::path& path,
                                        const std::vector<models::Goal>& goals);

/// Writes `content` to a temporary file beside `path` and renames it onto `path`. Throws
/// `telos::InputError` naming `path` when it cannot be written (the temporary is removed).
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

/// The shortest text that reads back as `x`.
[[nodiscard]] std::string format_number(double x);

}  // namespace telos::cli
