#include "telos/scenarios/log_inference.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "telos/core/input_error.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/assist/potential_field.hpp"
#include "telos/scenarios/fit_file.hpp"

namespace telos::scenarios {

namespace {

nlohmann::ordered_json config_json(const models::InferenceConfig& c) {
  nlohmann::ordered_json j;
  for (const auto& p : models::inference_parameters()) j[std::string(p.key)] = c.*(p.member);
  if (c.switch_rate_hz) j["switch_rate_hz"] = *c.switch_rate_hz;
  j["subspace"] = std::string(models::action_subspace_name(c.subspace));
  if (!c.prior.empty()) j["prior"] = c.prior;
  return j;
}

GoalFile load_configured_goals(const LogInferenceRequest& r) {
  GoalFile gf = load_goal_file(r.goals_file, r.overrides);
  if (!r.params.empty()) {
    apply_fit_file(r.params, &gf.config);
    if (const auto problem = gf.config.find_problem(gf.goals.size())) {
      throw InputError(InputLocation(r.params.string()), problem->message);
    }
  }
  return gf;
}

std::vector<IntentSpan> log_intent(const models::TeleopLog& log,
                                   const std::vector<models::Goal>& goals) {
  std::vector<IntentSpan> out;
  for (const models::LogRow& row : log.rows) {
    if (!row.goal) continue;
    if (out.empty() || out.back().goal != goals[*row.goal].name) {
      out.push_back({goals[*row.goal].name, row.t});
    }
  }
  return out;
}

}  // namespace

LogInference infer_log(const LogInferenceRequest& request, bool write_beliefs) {
  LogInference out;
  out.goal_file = load_configured_goals(request);
  const GoalFile& gf = out.goal_file;
  models::LogReadOptions read;
  read.columns = request.columns;
  read.trace_inference_rate_hz = gf.config.rate_hz;
  out.log = models::read_teleop_log(request.log_file, gf.goals, read);
  const std::size_t n = gf.goals.size();

  const models::EstimatorBank bank(gf.config);
  models::BankState state = bank.make_state(n);
  models::PotentialFieldConfig field;
  field.rotation = out.log.has_orientation;  // without orientation columns u_r has no rotation
  std::vector<Twist> autonomy(n);
  std::array<std::vector<models::StepRecord>, models::kEstimatorCount> records;
  if (write_beliefs) {
    out.beliefs_csv = "t,estimator,map,confidence";
    for (const auto& g : gf.goals) out.beliefs_csv += ",p_" + g.name;
    out.beliefs_csv += ",beta_mean\n";
  }
  for (const models::LogRow& row : out.log.rows) {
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
      if (write_beliefs) {
        std::string& csv = out.beliefs_csv;
        csv += format_double(row.t) + ',' + std::string(models::estimator_name(k)) + ',' +
               gf.goals[state.map(k)].name + ',' + format_double(state.confidence(k));
        for (const double p : b.probabilities()) csv += ',' + format_double(p);
        // Only the estimator with an online β has a posterior mean of it; the others: empty.
        csv += ',';
        if (k == models::EstimatorKind::kRbii2Adaptive) csv += format_double(state[k].beta_mean);
        csv += '\n';
      }
      if (row.goal)
        records[static_cast<std::size_t>(k)].push_back(models::StepRecord::of(b, *row.goal));
    }
  }
  if (out.log.has_goal) {
    for (const models::EstimatorKind k : models::kAllEstimators) {
      const auto e = static_cast<std::size_t>(k);
      out.metrics[e] =
          models::compute_metrics(records[e], gf.config.delta1, bank.estimator(k).probabilistic());
    }
  }
  out.intent = log_intent(out.log, gf.goals);
  return out;
}

std::string infer_summary_json(const LogInferenceRequest& request, const LogInference& inference,
                               const SummaryProvenance& provenance, const std::string& version) {
  const models::TeleopLog& log = inference.log;
  nlohmann::ordered_json j;
  j["version"] = version;
  j["status"] = log.has_goal ? "labelled" : "unlabelled";
  j["interface"] = request.interface ? nlohmann::ordered_json(std::string(
                                           models::interface_kind_name(*request.interface)))
                                     : nlohmann::ordered_json(nullptr);
  j["assistance"] = nullptr;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  if (log.has_goal) {
    for (const models::EstimatorKind k : models::kAllEstimators) {
      const std::string name(models::estimator_name(k));
      for (const auto& f : inference.metrics[static_cast<std::size_t>(k)]->fields()) {
        metrics[name + "." + f.name] = f.value;
      }
    }
    metrics["task.intent_changes"] = inference.intent.empty() ? 0 : inference.intent.size() - 1;
  }
  j["metrics"] = metrics;
  SummaryProvenance p = provenance;
  p.intent = inference.intent;
  j["provenance"] = provenance_json(p);
  nlohmann::ordered_json infer;
  infer["goals_file"] = request.goals_file.string();
  infer["log_file"] = request.log_file.string();
  infer["log_format"] = log.format == models::LogFormat::kTrace ? "trace" : "log";
  nlohmann::ordered_json columns = nlohmann::ordered_json::object();
  for (const auto& m : request.columns) columns[m.name] = m.column;
  infer["columns"] = columns;
  infer["inference_period"] = log.inference_period;
  infer["params"] = request.params.empty() ? nlohmann::ordered_json(nullptr)
                                           : nlohmann::ordered_json(request.params.string());
  infer["steps"] = log.rows.size();
  infer["labelled"] = log.has_goal;
  nlohmann::ordered_json goals = nlohmann::ordered_json::array();
  for (const auto& g : inference.goal_file.goals) goals.push_back(g.name);
  infer["goals"] = goals;
  infer["inference"] = config_json(inference.goal_file.config);
  j["infer"] = infer;
  return j.dump(2) + "\n";
}

std::string infer_table(const LogInference& inference) {
  if (!inference.log.has_goal) return "";
  std::string table;
  char line[160];
  std::snprintf(line, sizeof line, "%-15s %18s %20s %11s %10s\n", "estimator", "correct-confident",
                "incorrect-confident", "uncertain", "log-loss");
  table += line;
  for (const models::EstimatorKind k : models::kAllEstimators) {
    const models::EstimatorMetrics& m = *inference.metrics[static_cast<std::size_t>(k)];
    const std::string ll = m.log_loss ? format_double(std::round(*m.log_loss * 1e4) / 1e4) : "-";
    std::snprintf(line, sizeof line, "%-15s %16.1f %% %18.1f %% %9.1f %% %10s\n",
                  std::string(models::estimator_name(k)).c_str(), m.correct_confident_pct,
                  m.incorrect_confident_pct, m.uncertain_pct, ll.c_str());
    table += line;
  }
  return table;
}

}  // namespace telos::scenarios
