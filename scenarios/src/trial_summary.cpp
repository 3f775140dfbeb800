#include "telos/scenarios/trial_summary.hpp"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "telos/core/input_error.hpp"
#include "telos/core/trace_sink.hpp"
#include "telos/models/operator/control_interface.hpp"

namespace telos::scenarios {

std::string summary_json(const Scenario& scenario, const TrialResult& result,
                         const std::string& version) {
  nlohmann::json j;  // std::map underneath: keys come out sorted
  j["scenario"] = scenario.name;
  j["source"] = scenario.source;
  j["scenario_hash"] = scenario.content_hash;
  j["seed"] = result.seed;
  j["version"] = version;
  j["status"] = result.status;
  j["interface"] = std::string(models::interface_kind_name(scenario.interface));
  j["assistance"] = scenario.assistance.estimator
                        ? std::string(models::estimator_name(*scenario.assistance.estimator))
                        : std::string("none");
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : result.metric_list()) metrics[name] = value;
  j["metrics"] = metrics;
  return j.dump(2) + "\n";
}

std::string summary_table(const Scenario& scenario, const TrialResult& result) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%s  seed %llu  %s\n", scenario.name.c_str(),
                static_cast<unsigned long long>(result.seed), result.status.c_str());
  out += line;
  std::snprintf(line, sizeof line, "%-9s %8s %8s %8s %9s\n", "estimator", "correct%", "wrong%",
                "unsure%", "log-loss");
  out += line;
  for (std::size_t e = 0; e < models::kEstimatorCount; ++e) {
    const auto& m = result.estimators[e];
    char loss[32] = "-";
    if (m.log_loss) std::snprintf(loss, sizeof loss, "%.3f", *m.log_loss);
    std::snprintf(line, sizeof line, "%-9s %8.1f %8.1f %8.1f %9s\n",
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

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError({path.string()}, "cannot open for writing");
    out << text;
    out.flush();
    if (!out) throw InputError({path.string()}, "writing failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError({path.string()}, "cannot rename into place: " + ec.message());
}

}  // namespace telos::scenarios
