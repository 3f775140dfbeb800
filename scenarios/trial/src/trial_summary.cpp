#include "telos/scenarios/trial_summary.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "telos/core/input_error.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/operator/control_interface.hpp"

namespace telos::scenarios {

std::vector<IntentSpan> trial_intent(const Scenario& scenario, const TrialResult& result) {
  std::vector<IntentSpan> out;
  for (const models::IntentSegment& s : result.intent) {
    out.push_back({scenario.scene.goals()[s.goal].goal.name,
                   static_cast<double>(s.start_tick) * scenario.trial.dt_s});
  }
  return out;
}

nlohmann::ordered_json provenance_json(const SummaryProvenance& provenance) {
  nlohmann::ordered_json j;
  j["command"] = provenance.command;
  nlohmann::ordered_json set = nlohmann::ordered_json::object();
  for (const Override& o : provenance.overrides) set[o.path] = o.value;
  j["set"] = set;
  nlohmann::ordered_json intent;
  intent["goal"] = provenance.intent.empty() ? nlohmann::ordered_json(nullptr)
                                             : nlohmann::ordered_json(provenance.intent[0].goal);
  intent["changed"] = provenance.intent.size() > 1;
  nlohmann::ordered_json changes = nlohmann::ordered_json::array();
  for (std::size_t i = 1; i < provenance.intent.size(); ++i) {
    nlohmann::ordered_json c;
    c["time_s"] = provenance.intent[i].time_s;
    c["goal"] = provenance.intent[i].goal;
    changes.push_back(c);
  }
  intent["changes"] = changes;
  j["intent"] = intent;
  return j;
}

std::string summary_json(const Scenario& scenario, const TrialResult& result,
                         const std::string& version, const SummaryProvenance& provenance) {
  nlohmann::ordered_json j;  // keys in the documented order, not sorted
  j["scenario"] = scenario.name;
  j["source"] = scenario.source;
  j["scenario_hash"] = scenario.content_hash;
  j["seed"] = result.seed;
  j["version"] = version;
  j["status"] = to_string(result.status);
  j["interface"] = std::string(models::interface_kind_name(scenario.interface));
  j["assistance"] = scenario.assistance.estimator
                        ? std::string(models::estimator_name(*scenario.assistance.estimator))
                        : std::string("none");
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const auto& [name, value] : result.metric_list()) metrics[name] = value;
  j["metrics"] = metrics;
  SummaryProvenance p = provenance;
  p.intent = trial_intent(scenario, result);
  j["provenance"] = provenance_json(p);
  return j.dump(2) + "\n";
}

std::string summary_table(const Scenario& scenario, const TrialResult& result) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%s  seed %llu  %s\n", scenario.name.c_str(),
                static_cast<unsigned long long>(result.seed), to_string(result.status).c_str());
  out += line;
  std::snprintf(line, sizeof line, "%-15s %8s %8s %8s %9s\n", "estimator", "correct%", "wrong%",
                "unsure%", "log-loss");
  out += line;
  for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
    const auto& m = result.estimators[e];
    char loss[32] = "-";
    if (m.log_loss) std::snprintf(loss, sizeof loss, "%.3f", *m.log_loss);
    std::snprintf(line, sizeof line, "%-15s %8.1f %8.1f %8.1f %9s\n",
                  std::string(models::estimator_name(models::kAllEstimators[e])).c_str(),
                  m.correct_confident_pct, m.incorrect_confident_pct, m.uncertain_pct, loss);
    out += line;
  }
  std::snprintf(line, sizeof line,
                "task: %s in %.2f s, %lld mode switches, %lld collisions, %lld intent changes\n",
                result.task.completed ? "completed" : "not completed", result.task.time_s,
                static_cast<long long>(result.task.mode_switches),
                static_cast<long long>(result.task.collisions),
                static_cast<long long>(result.task.intent_changes));
  out += line;
  return out;
}

}  // namespace telos::scenarios
