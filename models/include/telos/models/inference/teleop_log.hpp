#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "telos/core/eigen.hpp"
#include "telos/core/pose.hpp"
#include "telos/models/inference/inference_config.hpp"
#include "telos/models/inference/step_features.hpp"
#include "telos/models/operator/control_mode.hpp"
#include "telos/models/world/goal.hpp"

namespace telos::models {

/// One row of a teleoperation log.
struct LogRow {
  int line = 0;    ///< 1-based line in the file
  double t = 0.0;  ///< s
  Pose pose;       ///< identity orientation without orientation columns
  Twist user_twist = Twist::Zero();
  ControlMode mode = ControlMode::kFull;
  std::optional<std::size_t> goal;  ///< the true goal, when the log has a `goal` column
};

/// A recorded teleoperation log: header `t,x,y,z[,qw,qx,qy,qz],vx,vy,vz[,wx,wy,wz][,mode][,goal]`
/// in any order, one row per inference step, times strictly increasing. Offline inference
/// (`telos infer`, `telos fit-beta`, `telos fit`) takes one inference step per row.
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
                                        const std::vector<Goal>& goals);

/// Throws `telos::InputError` at line 1 of `log` when it has no `goal` column; `purpose` says
/// what needs the labels (e.g. "fitting β").
void require_goal_column(const TeleopLog& log, const std::string& purpose);

/// The step features of every row of `log` (SPEC §4): the autonomy commands u_r(g) come from
/// the potential field of SPEC §6 toward `goals` (without rotation when the log has no
/// orientation columns). The features do not depend on β, κ, Δ or λ, so a fit computes them once.
[[nodiscard]] std::vector<StepFeatures> teleop_log_features(const TeleopLog& log,
                                                            std::span<const Goal> goals,
                                                            ActionSubspace subspace);

/// A labelled log as a fit reads it: the step features of every row and the row's true goal.
struct LabelledLog {
  std::vector<StepFeatures> features;
  std::vector<std::size_t> true_goals;
};

/// Reads the log at `path` (as `read_teleop_log`), requires its `goal` column (naming
/// `purpose` when it is missing) and computes its features (as `teleop_log_features`).
[[nodiscard]] LabelledLog read_labelled_log(const std::filesystem::path& path,
                                            const std::vector<Goal>& goals, ActionSubspace subspace,
                                            const std::string& purpose);

}  // namespace telos::models
