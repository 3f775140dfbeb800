#include "telos/models/inference/teleop_log.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string_view>
#include <system_error>

#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/input_file.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/inference_input.hpp"

namespace telos::models {

namespace {

// Columns of a log, in the order the header may name them.
enum Column : std::size_t {
  kT,
  kX,
  kY,
  kZ,
  kQw,
  kQx,
  kQy,
  kQz,
  kVx,
  kVy,
  kVz,
  kWx,
  kWy,
  kWz,
  kMode,
  kGoal,
  kColumnCount
};
constexpr std::array<std::string_view, kColumnCount> kColumnNames = {
    "t", "x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz", "mode", "goal"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

std::string join_names(const std::vector<Goal>& goals) {
  std::string s;
  for (const auto& g : goals) s += (s.empty() ? "" : ", ") + g.name;
  return s;
}

std::string mode_names() {
  std::string s;
  for (int i = 0; i < kControlModeCount; ++i) {
    s += (i == 0 ? "" : ", ") + std::string(control_mode_name(static_cast<ControlMode>(i)));
  }
  return s;
}

// A trace's columns that a log reads, as (log column, trace column).
constexpr std::array<std::pair<Column, std::string_view>, 16> kTraceColumns = {{
    {kT, "t"},
    {kX, "ee_x"},
    {kY, "ee_y"},
    {kZ, "ee_z"},
    {kQw, "ee_qw"},
    {kQx, "ee_qx"},
    {kQy, "ee_qy"},
    {kQz, "ee_qz"},
    {kVx, "uh_vx"},
    {kVy, "uh_vy"},
    {kVz, "uh_vz"},
    {kWx, "uh_wx"},
    {kWy, "uh_wy"},
    {kWz, "uh_wz"},
    {kMode, "mode"},
    {kGoal, "true_goal"},
}};

std::optional<Column> log_column(std::string_view name) {
  for (std::size_t c = 0; c < kColumnCount; ++c) {
    if (name == kColumnNames[c]) return static_cast<Column>(c);
  }
  return std::nullopt;
}

constexpr const char* kColumnList =
    "t, x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, wz, mode or goal";

/// The file column read for each log column, from the header and the format's column map.
using HeaderIndex = std::array<std::optional<std::size_t>, kColumnCount>;

HeaderIndex index_header(const std::vector<std::string_view>& header, LogFormat format,
                         const LogReadOptions& options, const std::string& file) {
  const auto fail = [&](const std::string& what) -> void {
    throw InputError(InputLocation(file, 1), what);
  };
  // Which file column name each log column is read from.
  std::array<std::optional<std::string>, kColumnCount> source{};
  if (format == LogFormat::kTrace) {
    for (const auto& [c, name] : kTraceColumns) source[c] = std::string(name);
  }
  for (const ColumnMapping& m : options.columns) source[*log_column(m.name)] = m.column;
  const bool ignore_unknown = format == LogFormat::kTrace || !options.columns.empty();
  HeaderIndex index{};
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::optional<Column> which;
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      const bool mapped = source[c] ? header[i] == *source[c] : header[i] == kColumnNames[c];
      if (mapped) which = static_cast<Column>(c);
    }
    const std::string col = "column " + std::to_string(i + 1) + " '" + std::string(header[i]) + "'";
    if (!which) {
      if (ignore_unknown) continue;
      fail(col + ": unknown column; expected " + kColumnList +
           " (or map it with --columns name=column)");
    }
    if (index[*which]) fail(col + ": duplicate column");
    index[*which] = i;
  }
  for (const ColumnMapping& m : options.columns) {
    if (!index[*log_column(m.name)]) {
      throw InputError(InputLocation("--columns"), "'" + m.name + "=" + m.column +
                                                       "': the header of " + file +
                                                       " has no column '" + m.column + "'");
    }
  }
  for (const Column c : {kT, kX, kY, kZ, kVx, kVy, kVz}) {
    if (!index[c]) {
      const std::string name(kColumnNames[c]);
      fail("missing required column '" + (source[c] ? *source[c] : name) + "'" +
           (source[c] && *source[c] != name ? " (the log's '" + name + "')" : ""));
    }
  }
  return index;
}

std::vector<std::string_view> split_lines(const std::string& text) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t nl = text.find('\n', start);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    lines.push_back(std::string_view(text).substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

/// Keeps every `period`-th row from the first (a trace's inference ticks).
void thin_rows(std::size_t period, std::vector<LogRow>* rows) {
  std::vector<LogRow> kept;
  for (std::size_t i = 0; i < rows->size(); i += period) kept.push_back((*rows)[i]);
  *rows = std::move(kept);
}

}  // namespace

std::vector<ColumnMapping> parse_column_mappings(std::string_view text) {
  std::vector<ColumnMapping> out;
  for (const std::string_view item : split(text)) {
    const auto fail = [&](const std::string& what) -> void {
      throw InputError(InputLocation("--columns"), "'" + std::string(item) + "': " + what);
    };
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == item.size()) {
      fail("expected name=column, e.g. x=ee_x");
    }
    const std::string name(trim(item.substr(0, eq)));
    const std::string column(trim(item.substr(eq + 1)));
    if (!log_column(name)) fail("unknown log column '" + name + "'; expected " + kColumnList);
    for (const auto& m : out) {
      if (m.name == name) fail("log column '" + name + "' is mapped twice");
    }
    out.push_back({name, column});
  }
  return out;
}

bool is_trace_header(std::string_view header_line) {
  bool t = false, q1 = false, ee_x = false, uh_vx = false;
  for (const std::string_view f : split(header_line)) {
    t = t || f == "t";
    q1 = q1 || f == "q1";
    ee_x = ee_x || f == "ee_x";
    uh_vx = uh_vx || f == "uh_vx";
  }
  return t && q1 && ee_x && uh_vx;
}

namespace {

LogRow read_row(const std::vector<std::string_view>& header,
                const std::vector<std::string_view>& fields, const HeaderIndex& index, int line,
                const TeleopLog& log, const std::vector<Goal>& goals) {
  const auto fail = [&](const std::string& what) -> void {
    throw InputError(InputLocation(log.file, line), what);
  };
  const auto col = [&](Column c) {
    return "column " + std::to_string(*index[c] + 1) + " '" + std::string(header[*index[c]]) + "'";
  };
  const auto number = [&](Column c) {
    const std::string_view f = fields[*index[c]];
    double v = 0.0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size()) {
      fail(col(c) + ": expected a number, got '" + std::string(f) + "'");
    }
    if (!std::isfinite(v))
      fail(col(c) + ": expected a finite number, got '" + std::string(f) + "'");
    return v;
  };
  LogRow row;
  row.line = line;
  row.t = number(kT);
  if (!log.rows.empty() && !(row.t > log.rows.back().t)) {
    fail(col(kT) + ": expected a time after the previous row's " +
         format_double(log.rows.back().t) + " s, got " + format_double(row.t));
  }
  const auto bounded = [&](Column c, double bound, const char* unit) {
    const double v = number(c);
    if (std::abs(v) > bound) {
      fail(col(c) + ": expected a value within +-" + format_double(bound) + " " + unit + ", got " +
           format_double(v));
    }
    return v;
  };
  row.pose.position = Vec3(bounded(kX, kMaxPositionM, "m"), bounded(kY, kMaxPositionM, "m"),
                           bounded(kZ, kMaxPositionM, "m"));
  if (log.has_orientation) {
    const Quat q(number(kQw), number(kQx), number(kQy), number(kQz));
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      fail("columns qw, qx, qy, qz: expected a unit quaternion, got norm " +
           format_double(q.norm()));
    }
    row.pose.orientation = q.normalized();
  }
  row.user_twist.head<3>() =
      Vec3(bounded(kVx, kMaxLogSpeed, "m/s"), bounded(kVy, kMaxLogSpeed, "m/s"),
           bounded(kVz, kMaxLogSpeed, "m/s"));
  if (log.has_angular) {
    row.user_twist.tail<3>() =
        Vec3(bounded(kWx, kMaxLogSpeed, "rad/s"), bounded(kWy, kMaxLogSpeed, "rad/s"),
             bounded(kWz, kMaxLogSpeed, "rad/s"));
  }
  if (log.has_mode) {
    const std::string_view m = fields[*index[kMode]];
    const auto mode = parse_control_mode(m);
    if (!mode) {
      fail(col(kMode) + ": unknown mode '" + std::string(m) +
           "'; expected one of: " + mode_names());
    }
    row.mode = *mode;
  }
  if (log.has_goal) {
    const std::string_view g = fields[*index[kGoal]];
    const auto k = find_goal(goals, g);
    if (!k) {
      fail(col(kGoal) + ": unknown goal '" + std::string(g) +
           "'; expected one of: " + join_names(goals));
    }
    row.goal = *k;
  }
  return row;
}

}  // namespace

TeleopLog read_teleop_log(const std::filesystem::path& path, const std::vector<Goal>& goals,
                          const LogReadOptions& options) {
  TeleopLog log;
  log.file = path.string();
  const auto fail = [&](int line, const std::string& what) -> void {
    throw InputError(InputLocation(log.file, line), what);
  };
  const std::string text = read_input_file(path, kMaxLogFileBytes);
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines.empty() || trim(lines[0]).empty()) {
    fail(1,
         "expected a header line naming the columns (t, x, y, z, vx, vy, vz, ...); the "
         "file is empty");
  }
  // An explicit column map says how to read the file, even a trace's.
  if (options.columns.empty() && is_trace_header(lines[0])) log.format = LogFormat::kTrace;
  const auto header = split(lines[0]);
  const HeaderIndex index = index_header(header, log.format, options, log.file);
  const auto group = [&](std::initializer_list<Column> cols, const char* what) {
    std::size_t present = 0;
    for (const Column c : cols) present += index[c] ? 1 : 0;
    if (present != 0 && present != cols.size()) {
      fail(1, std::string("expected all of ") + what + " or none of them");
    }
    return present != 0;
  };
  log.has_orientation = group({kQw, kQx, kQy, kQz}, "qw, qx, qy, qz");
  log.has_angular = group({kWx, kWy, kWz}, "wx, wy, wz");
  log.has_mode = index[kMode].has_value();
  log.has_goal = index[kGoal].has_value();

  // Rows. Only the last line may be empty (the file's final newline).
  std::size_t last = lines.size();
  while (last > 1 && trim(lines[last - 1]).empty()) --last;
  for (std::size_t li = 1; li < last; ++li) {
    const int line = static_cast<int>(li + 1);
    const auto fields = split(lines[li]);
    if (fields.size() != header.size()) {
      fail(line, "expected " + std::to_string(header.size()) +
                     " comma-separated fields as in the header, got " +
                     std::to_string(fields.size()));
    }
    log.rows.push_back(read_row(header, fields, index, line, log, goals));
  }
  if (log.rows.empty()) fail(2, "expected at least one data row after the header");
  if (log.format == LogFormat::kTrace && log.rows.size() > 1) {
    const double dt = log.rows[1].t - log.rows[0].t;
    const double period = 1.0 / (dt * options.trace_inference_rate_hz);
    log.inference_period = static_cast<std::size_t>(std::max<long long>(1, std::llround(period)));
    thin_rows(log.inference_period, &log.rows);
  }
  return log;
}

void require_goal_column(const TeleopLog& log, const std::string& purpose) {
  if (!log.has_goal) {
    throw InputError(InputLocation(log.file, 1),
                     "expected a 'goal' column: " + purpose + " needs the true goal of every row");
  }
}

std::vector<StepFeatures> teleop_log_features(const TeleopLog& log, std::span<const Goal> goals,
                                              ActionSubspace subspace) {
  PotentialFieldConfig field;
  field.rotation = log.has_orientation;  // without orientation columns u_r has no rotation
  std::vector<Twist> autonomy(goals.size());
  std::vector<StepFeatures> out(log.rows.size());
  for (std::size_t i = 0; i < log.rows.size(); ++i) {
    const LogRow& row = log.rows[i];
    potential_field_twists(row.pose, goals, {}, field, autonomy);
    InferenceInput in;
    in.time_s = row.t;
    in.end_effector = row.pose;
    in.user_twist = row.user_twist;
    in.mode = row.mode;
    in.autonomy_twists = autonomy;
    in.goals = goals;
    compute_step_features(in, subspace, &out[i]);
  }
  return out;
}

LabelledLog read_labelled_log(const std::filesystem::path& path, const std::vector<Goal>& goals,
                              ActionSubspace subspace, const std::string& purpose) {
  const TeleopLog log = read_teleop_log(path, goals);
  require_goal_column(log, purpose);
  LabelledLog out;
  out.features = teleop_log_features(log, goals, subspace);
  out.true_goals.reserve(log.rows.size());
  for (const LogRow& row : log.rows) out.true_goals.push_back(*row.goal);
  return out;
}

}  // namespace telos::models
