// `telos infer`: runs the four intent estimators over a recorded teleoperation log.
#include "telos/command_infer.hpp"

#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <system_error>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::cli {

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

std::string join_names(const std::vector<models::Goal>& goals) {
  std::string s;
  for (const auto& g : goals) s += (s.empty() ? "" : ", ") + g.name;
  return s;
}

std::string mode_names() {
  std::string s;
  for (int i = 0; i < models::kControlModeCount; ++i) {
    s += (i == 0 ? "" : ", ") +
         std::string(models::control_mode_name(static_cast<models::ControlMode>(i)));
  }
  return s;
}

}  // namespace

std::string format_number(double x) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
}

GoalFile load_goal_file(const std::filesystem::path& path,
                        const std::vector<std::string>& overrides) {
  std::vector<scenarios::Override> parsed;
  for (const auto& o : overrides) parsed.push_back(scenarios::parse_override(o));
  const auto root = scenarios::YamlNode::load_file(path, parsed);
  if (!root.is_map()) root.fail("expected a map with a 'goals' list");
  GoalFile out;
  // A full scenario's goals may name the object they grasp.
  out.goals = scenarios::read_goals(root.at("goals"), {"object"});
  if (const auto section = root.find("inference")) {
    out.config = scenarios::read_inference(*section, out.goals.size());
  } else if (const auto problem = out.config.find_problem(out.goals.size())) {
    throw InputError(root.at("goals").location(),
                     problem->message +
                         " (the default value; set it in an 'inference' section "
                         "or with --set)");
  }
  return out;
}

TeleopLog read_teleop_log(const std::filesystem::path& path,
                          const std::vector<models::Goal>& goals) {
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
                     format_number(log.rows.back().t) + " s, got " + format_number(row.t));
    }
    row.pose.position = Vec3(number(kX), number(kY), number(kZ));
    if (log.has_orientation) {
      const Quat q(number(kQw), number(kQx), number(kQy), number(kQz));
      if (std::abs(q.norm() - 1.0) > 1e-3) {
        fail(line, "columns qw, qx, qy, qz: expected a unit quaternion, got norm " +
                       format_number(q.norm()));
      }
      row.pose.orientation = q.normalized();
    }
    row.user_twist.head<3>() = Vec3(number(kVx), number(kVy), number(kVz));
    if (log.has_angular) row.user_twist.tail<3>() = Vec3(number(kWx), number(kWy), number(kWz));
    if (log.has_mode) {
      const std::string_view m = fields[*index[kMode]];
      const auto mode = models::parse_control_mode(m);
      if (!mode) {
        fail(line, "column " + std::to_string(*index[kMode] + 1) + " 'mode': unknown mode '" +
                       std::string(m) + "'; expected one of: " + mode_names());
      }
      row.mode = *mode;
    }
    if (log.has_goal) {
      const std::string_view g = fields[*index[kGoal]];
      const auto k = models::find_goal(goals, g);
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

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  const std::filesystem::path tmp =
      path.string() + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(InputLocation(path.string()), "cannot write the output file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(InputLocation(path.string()), "cannot write the output file: " + ec.message());
  }
}

namespace {

struct InferOptions {
  std::string goals;
  std::string log;
  std::string out;
  std::string summary;
  std::vector<std::string> overrides;
};

nlohmann::ordered_json config_json(const models::InferenceConfig& c) {
  nlohmann::ordered_json j;
  for (const auto& p : models::inference_parameters()) j[std::string(p.key)] = c.*(p.member);
  j["subspace"] = std::string(models::action_subspace_name(c.subspace));
  if (!c.prior.empty()) j["prior"] = c.prior;
  return j;
}

void run_infer(const InferOptions& o) {
  const GoalFile gf = load_goal_file(o.goals, o.overrides);
  const TeleopLog log = read_teleop_log(o.log, gf.goals);
  const std::size_t n = gf.goals.size();

  const models::EstimatorBank bank(gf.config);
  models::BankState state = bank.make_state(n);
  models::PotentialFieldConfig field;
  field.rotation = log.has_orientation;  // without orientation columns u_r has no rotation
  std::vector<Twist> autonomy(n);
  std::array<std::vector<models::StepRecord>, models::kEstimatorCount> records;

  std::string beliefs = "t,estimator,map,confidence";
  for (const auto& g : gf.goals) beliefs += ",p_" + g.name;
  beliefs += '\n';
  for (const LogRow& row : log.rows) {
    models::potential_field_twists(row.pose, gf.goals, {}, field, autonomy);
    models::InferenceInput in;
    in.time_s = row.t;
    in.end_effector = row.pose;
    in.user_twist = row.user_twist;
    in.mode = row.mode;
    in.autonomy_twists = autonomy;
    in.goals = gf.goals;
    bank.step(in, &state);
    for (const models::EstimatorKind k : models::kAllEstimators) {
      const auto& b = state.belief(k);
      if (!o.out.empty()) {
        beliefs += format_number(row.t) + ',' + std::string(models::estimator_name(k)) + ',' +
                   gf.goals[state.map(k)].name + ',' + format_number(state.confidence(k));
        for (const double p : b.probabilities()) beliefs += ',' + format_number(p);
        beliefs += '\n';
      }
      if (row.goal) {
        records[static_cast<std::size_t>(k)].push_back(models::StepRecord::of(b, *row.goal));
      }
    }
  }

  nlohmann::ordered_json summary;
  summary["telos_version"] = TELOS_VERSION;
  summary["goals_file"] = o.goals;
  summary["log_file"] = o.log;
  summary["steps"] = log.rows.size();
  summary["labelled"] = log.has_goal;
  for (const auto& g : gf.goals) summary["goals"].push_back(g.name);
  summary["inference"] = config_json(gf.config);
  std::string table;
  if (log.has_goal) {
    char line[160];
    std::snprintf(line, sizeof line, "%-9s %18s %20s %11s %10s\n", "estimator", "correct-confident",
                  "incorrect-confident", "uncertain", "log-loss");
    table += line;
    for (const models::EstimatorKind k : models::kAllEstimators) {
      const auto& est = bank.estimator(k);
      const auto m = models::compute_metrics(records[static_cast<std::size_t>(k)], gf.config.delta1,
                                             est.probabilistic());
      nlohmann::ordered_json j;
      for (const auto& f : m.fields()) j[f.name] = f.value;
      summary["estimators"][std::string(est.name())] = j;
      const std::string ll = m.log_loss ? format_number(std::round(*m.log_loss * 1e4) / 1e4) : "-";
      std::snprintf(line, sizeof line, "%-9s %16.1f %% %18.1f %% %9.1f %% %10s\n",
                    std::string(est.name()).c_str(), m.correct_confident_pct,
                    m.incorrect_confident_pct, m.uncertain_pct, ll.c_str());
      table += line;
    }
  } else {
    for (const models::EstimatorKind k : models::kAllEstimators) {
      summary["estimators"][std::string(models::estimator_name(k))] = nullptr;
    }
  }

  // Everything is computed; only now do files appear.
  if (!o.out.empty()) write_file_atomically(o.out, beliefs);
  if (!o.summary.empty()) write_file_atomically(o.summary, summary.dump(2) + "\n");
  std::printf("%zu steps, %zu goals, 4 estimators%s\n", log.rows.size(), n,
              log.has_goal ? "" : " (no 'goal' column: no metrics)");
  std::fputs(table.c_str(), stdout);
}

void add_infer(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<InferOptions>();
  auto* cmd = app.add_subcommand(
      "infer", "run the four intent estimators over a recorded teleoperation log (CSV)");
  cmd->add_option("--goals", options->goals, "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("log", options->log, "teleoperation log (CSV), one inference step per row")
      ->required();
  cmd->add_option("--out", options->out, "write each step's beliefs here (CSV)");
  cmd->add_option("--summary", options->summary, "write every metric per estimator here (JSON)");
  cmd->add_option("--set", options->overrides, "override a goal-file value: key.path=value")
      ->allow_extra_args(false);
  cmd->callback([options] { run_infer(*options); });
}

const bool infer_registered = register_command({"infer", 20, add_infer});

}  // namespace

}  // namespace telos::cli
