#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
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

/// What kind of CSV a log was read from.
enum class LogFormat : std::uint8_t {
  kLog,    ///< telos's log format, columns named as the log's (or mapped by `LogReadOptions`)
  kTrace,  ///< a `trace.csv` of `telos run` or `telos hil`, one row per tick
};

/// One `--columns` entry: the log column `name` is read from the file's column `column`.
struct ColumnMapping {
  std::string
      name;  ///< a log column: t, x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz, mode, goal
  std::string column;  ///< the header name of the file's column
};

/// How `read_teleop_log` reads a CSV.
struct LogReadOptions {
  /// Log columns read from other file columns. When not empty, file columns that are neither
  /// mapped nor named as a log column are ignored (a CSV of one's own has columns of its own).
  std::vector<ColumnMapping> columns;
  /// For a trace: the inference rate (Hz) whose ticks become rows — every
  /// k = round(1 / (dt · rate))-th tick from tick 0, dt being the trace's first time step, as the
  /// simulation runs its estimators.
  double trace_inference_rate_hz = 10.0;
};

/// Parses a `--columns` value "name=column,name=column,...". Throws `telos::InputError` naming
/// `--columns` and the entry for a missing '=', an unknown log column or one named twice.
[[nodiscard]] std::vector<ColumnMapping> parse_column_mappings(std::string_view text);

/// A header is a trace's when it names `t`, `q1`, `ee_x` and `uh_vx` (every `telos run` and
/// `telos hil` trace does). Its columns map to the log's as `ee_x,ee_y,ee_z` → x, y, z;
/// `ee_qw…ee_qz` → qw…qz; `uh_vx…uh_wz` → vx…wz; `mode` → mode; `true_goal` → goal; the rest
/// is ignored.
[[nodiscard]] bool is_trace_header(std::string_view header_line);

/// The largest |component| of a log row's user command: 1000 (m/s for vx, vy, vz; rad/s for wx,
/// wy, wz), far beyond any arm's speed. Bounding it keeps every action angle finite.
inline constexpr double kMaxLogSpeed = 1e3;

/// A recorded teleoperation log: header `t,x,y,z[,qw,qx,qy,qz],vx,vy,vz[,wx,wy,wz][,mode][,goal]`
/// in any order, one row per inference step, times strictly increasing. Offline inference
/// (`telos infer`, `telos fit-beta`, `telos fit`) takes one inference step per row.
struct TeleopLog {
  std::string file;
  LogFormat format = LogFormat::kLog;
  std::size_t inference_period = 1;  ///< a trace: one row every this many ticks (else 1)
  bool has_orientation = false;
  bool has_angular = false;
  bool has_mode = false;
  bool has_goal = false;
  std::vector<LogRow> rows;
};

/// Reads and checks the log at `path` against `goals`; a trace (`is_trace_header`) is read
/// through its column map and thinned to the inference ticks. Throws `telos::InputError`
/// "file:line: what was expected" for a missing or unknown column, a non-number, NaN or Inf, a
/// position beyond `kMaxPositionM` or a command beyond `kMaxLogSpeed`, time not increasing, an
/// unknown mode or goal name, a wrong field count, or an empty file; and naming `--columns` for a
/// mapped column the header does not have.
[[nodiscard]] TeleopLog read_teleop_log(const std::filesystem::path& path,
                                        const std::vector<Goal>& goals,
                                        const LogReadOptions& options = {});

/// Throws `telos::InputError` at line 1 of `log` when it has no `goal` column; `purpose` says
/// what needs the labels (e.g. "fitting β").
void require_goal_column(const TeleopLog& log, const std::string& purpose);

/// The step features of every row of `log` (docs/model.md): the autonomy commands u_r(g) come from
/// the potential field of docs/model.md toward `goals` (without rotation when the log has no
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
