// `telos infer`: runs the intent estimators over a recorded teleoperation log.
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
#include "telos/models/inference/teleop_log.hpp"
#include "telos/models/metrics/estimator_metrics.hpp"
#include "telos/scenarios/fit_file.hpp"
#include "telos/scenarios/inference_section.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::cli {

std::string format_number(double x) {
  std::array<char, 32> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), r.ptr);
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
  std::string params;
  std::vector<std::string> overrides;
};

nlohmann::ordered_json config_json(const models::InferenceConfig& c) {
  nlohmann::ordered_json j;
  for (const auto& p : models::inference_parameters()) j[std::string(p.key)] = c.*(p.member);
  if (c.switch_rate_hz) j["switch_rate_hz"] = *c.switch_rate_hz;
  j["subspace"] = std::string(models::action_subspace_name(c.subspace));
  if (!c.prior.empty()) j["prior"] = c.prior;
  return j;
}

void run_infer(const InferOptions& o) {
  scenarios::GoalFile gf = scenarios::load_goal_file(o.goals, o.overrides);
  if (!o.params.empty()) {
    scenarios::apply_fit_file(o.params, &gf.config);
    if (const auto problem = gf.config.find_problem(gf.goals.size())) {
      throw InputError(InputLocation(o.params), problem->message);
    }
  }
  const models::TeleopLog log = models::read_teleop_log(o.log, gf.goals);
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
  for (const models::LogRow& row : log.rows) {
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
    std::snprintf(line, sizeof line, "%-15s %18s %20s %11s %10s\n", "estimator",
                  "correct-confident", "incorrect-confident", "uncertain", "log-loss");
    table += line;
    for (const models::EstimatorKind k : models::kAllEstimators) {
      const auto& est = bank.estimator(k);
      const auto m = models::compute_metrics(records[static_cast<std::size_t>(k)], gf.config.delta1,
                                             est.probabilistic());
      nlohmann::ordered_json j;
      for (const auto& f : m.fields()) j[f.name] = f.value;
      summary["estimators"][std::string(est.name())] = j;
      const std::string ll = m.log_loss ? format_number(std::round(*m.log_loss * 1e4) / 1e4) : "-";
      std::snprintf(line, sizeof line, "%-15s %16.1f %% %18.1f %% %9.1f %% %10s\n",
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
  std::printf("%zu steps, %zu goals, %zu estimators%s\n", log.rows.size(), n,
              models::kEstimatorCount, log.has_goal ? "" : " (no 'goal' column: no metrics)");
  std::fputs(table.c_str(), stdout);
}

void add_infer(CLI::App& app, int* /*exit_code*/) {
  auto options = std::make_shared<InferOptions>();
  auto* cmd = app.add_subcommand(
      "infer", "run the intent estimators over a recorded teleoperation log (CSV)");
  cmd->add_option("--goals", options->goals, "goal file (YAML): goals and optional inference")
      ->required();
  cmd->add_option("log", options->log, "teleoperation log (CSV), one inference step per row")
      ->required();
  cmd->add_option("--out", options->out, "write each step's beliefs here (CSV)");
  cmd->add_option("--summary", options->summary, "write every metric per estimator here (JSON)");
  cmd->add_option("--params", options->params,
                  "apply the fitted parameters of this fit file (JSON from telos fit)");
  cmd->add_option("--set", options->overrides, "override a goal-file value: key.path=value")
      ->allow_extra_args(false);
  cmd->callback([options] { run_infer(*options); });
}

const bool infer_registered = register_command({"infer", 20, add_infer});

}  // namespace

}  // namespace telos::cli
