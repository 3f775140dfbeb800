#include "telos/models/inference/teleop_log.hpp"

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "telos/core/input_error.hpp"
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

std::string number_text(double x) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

}  // namespace

TeleopLog read_teleop_log(const std::filesystem::path& path, const std::vector<Goal>& goals) {
  TeleopLog log;
  log.file = path.string();
  const auto fail = [&](int line, const std::string& what) -> void {
    throw InputError(InputLocation(log.file, line), what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(InputLocation(log.file),
                     std::string("cannot open the log: ") + std::strerror(errno));
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    const std::size_t nl = text.find('\n', start);
    const std::size_t end = nl == std::string::npos ? text.size() : nl;
    lines.push_back(std::string_view(text).substr(start, end - start));
    start = end + 1;
  }
  if (lines.empty() || trim(lines[0]).empty()) {
    fail(1,
         "expected a header line naming the columns (t, x, y, z, vx, vy, vz, ...); the "
         "file is empty");
  }

  // Header.
  std::array<std::optional<std::size_t>, kColumnCount> index{};
  const auto header = split(lines[0]);
  for (std::size_t i = 0; i < header.size(); ++i) {
    std::optional<std::size_t> which;
    for (std::size_t c = 0; c < kColumnCount; ++c) {
      if (header[i] == kColumnNames[c]) which = c;
    }
    const std::string col = "column " + std::to_string(i + 1) + " '" + std::string(header[i]) + "'";
    if (!which) {
      fail(1, col +
                  ": unknown column; expected t, x, y, z, qw, qx, qy, qz, vx, vy, vz, wx, wy, "
                  "wz, mode or goal");
    }
    if (index[*which]) fail(1, col + ": duplicate column");
    index[*which] = i;
  }
  for (const Column c : {kT, kX, kY, kZ, kVx, kVy, kVz}) {
    if (!index[c]) fail(1, "missing required column '" + std::string(kColumnNames[c]) + "'");
  }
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
                     " comma-separated fields as in "
                     "the header, got " +
                     std::to_string(fields.size()));
    }
    const auto number = [&](Column c) {
      const std::size_t i = *index[c];
      const std::string_view f = fields[i];
      double v = 0.0;
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      const std::string col =
          "column " + std::to_string(i + 1) + " '" + std::string(kColumnNames[c]) + "'";
      if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size()) {
        fail(line, col + ": expected a number, got '" + std::string(f) + "'");
      }
      if (!std::isfinite(v))
        fail(line, col + ": expected a finite number, got '" + std::string(f) + "'");
      return v;
    };
    LogRow row;
    row.line = line;
    row.t = number(kT);
    if (!log.rows.empty() && !(row.t > log.rows.back().t)) {
      fail(line, "column " + std::to_string(*index[kT] + 1) +
                     " 't': expected a time after the previous row's " +
                     number_text(log.rows.back().t) + " s, got " + number_text(row.t));
    }
    row.pose.position = Vec3(number(kX), number(kY), number(kZ));
    if (log.has_orientation) {
      const Quat q(number(kQw), number(kQx), number(kQy), number(kQz));
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        fail(line, "columns qw, qx, qy, qz: expected a unit quaternion, got norm " +
                       number_text(q.norm()));
      }
      row.pose.orientation = q.normalized();
    }
    row.user_twist.head<3>() = Vec3(number(kVx), number(kVy), number(kVz));
    if (log.has_angular) row.user_twist.tail<3>() = Vec3(number(kWx), number(kWy), number(kWz));
    if (log.has_mode) {
      const std::string_view m = fields[*index[kMode]];
      const auto mode = parse_control_mode(m);
      if (!mode) {
        fail(line, "column " + std::to_string(*index[kMode] + 1) + " 'mode': unknown mode '" +
                       std::string(m) + "'; expected one of: " + mode_names());
      }
      row.mode = *mode;
    }
    if (log.has_goal) {
      const std::string_view g = fields[*index[kGoal]];
      const auto k = find_goal(goals, g);
      if (!k) {
        fail(line, "column " + std::to_string(*index[kGoal] + 1) + " 'goal': unknown goal '" +
                       std::string(g) + "'; expected one of: " + join_names(goals));
      }
      row.goal = *k;
    }
    log.rows.push_back(row);
  }
  if (log.rows.empty()) fail(2, "expected at least one data row after the header");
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
