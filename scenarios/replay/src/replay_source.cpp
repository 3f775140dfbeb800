#include "telos/scenarios/replay_source.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "telos/core/csv_trace_writer.hpp"
#include "telos/core/input_error.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/trial_summary.hpp"

namespace telos::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStudyScenarioKey = "study.scenario";

nlohmann::json read_summary(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError({path.string()}, "cannot read the trial's summary");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path.string()}, std::string("not a JSON summary: ") + e.what());
  }
}

std::string string_key(const nlohmann::json& j, const char* key, const fs::path& path) {
  if (!j.contains(key) || !j[key].is_string()) {
    throw InputError({path.string()}, std::string("expected a string '") + key + "'");
  }
  return j[key].get<std::string>();
}

std::string cell_text(const std::vector<Override>& cell) {
  std::string out;
  for (const auto& o : cell) out += (out.empty() ? "" : ", ") + o.path + "=" + o.value;
  return out;
}

const TrialRecord& find_trial(const std::vector<TrialRecord>& stored, const StoredTrialRequest& r) {
  for (const auto& t : stored) {
    if (t.cell == r.cell && t.trial == r.trial) return t;
  }
  throw InputError({r.db.string()}, "no stored trial at cell " + std::to_string(r.cell) +
                                        ", trial " + std::to_string(r.trial));
}

bool same_value(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

void check_outcome(const TrialRecord& stored, const TrialResult& result,
                   const StoredTrialRequest& r) {
  const std::string where = "cell " + std::to_string(r.cell) + " trial " + std::to_string(r.trial);
  const std::string fix = ": the scenario file or the --set values are not the sweep's";
  if (stored.status != result.status) {
    throw InputError({r.db.string()}, where + " re-ran to status '" + to_string(result.status) +
                                          "', stored '" + to_string(stored.status) + "'" + fix);
  }
  const auto metrics = result.metric_list();
  for (const auto& [name, value] : stored.metrics) {
    for (const auto& [n, v] : metrics) {
      if (n == name && !same_value(v, value)) {
        throw InputError({r.db.string()}, where + " re-ran to " + name + " = " + std::to_string(v) +
                                              ", stored " + std::to_string(value) + fix);
      }
    }
  }
}

/// The `--set` values a run recorded in its summary's provenance (`provenance.set`, path →
/// YAML text, in the order given), so a replay needs no `--set` of its own.
std::vector<Override> recorded_overrides(const nlohmann::json& summary, const fs::path& path) {
  std::vector<Override> out;
  const auto provenance = summary.find("provenance");
  if (provenance == summary.end() || !provenance->is_object()) return out;
  const auto set = provenance->find("set");
  if (set == provenance->end()) return out;
  if (!set->is_object()) {
    throw InputError({path.string()}, "provenance.set: expected an object of key paths");
  }
  for (const auto& [key, value] : set->items()) {
    if (!value.is_string()) {
      throw InputError({path.string()}, "provenance.set." + key + ": expected the value's text");
    }
    out.push_back({key, value.get<std::string>()});
  }
  return out;
}

}  // namespace

ReplaySource locate_replay(const fs::path& trace, const std::optional<fs::path>& scenario_path,
                           const std::vector<Override>& overrides) {
  if (!fs::is_regular_file(trace)) throw InputError({trace.string()}, "no such trace file");
  const fs::path summary_path = trace.parent_path() / "summary.json";
  const bool has_summary = fs::exists(summary_path);
  if (!has_summary && !scenario_path) {
    throw InputError({summary_path.string()},
                     "no summary.json beside the trace to name its scenario: pass --scenario FILE");
  }
  std::optional<nlohmann::json> summary;
  if (has_summary) summary = read_summary(summary_path);
  const fs::path file =
      scenario_path ? *scenario_path : fs::path(string_key(*summary, "source", summary_path));
  ReplaySource out;
  out.trace = trace;
  // Explicit --set values replace the recorded ones as a whole; none given: the run's own.
  out.scenario = load_scenario(file, overrides.empty() && summary
                                         ? recorded_overrides(*summary, summary_path)
                                         : overrides);
  if (summary) {
    const std::string hash = string_key(*summary, "scenario_hash", summary_path);
    if (hash != out.scenario.content_hash) {
      throw InputError({summary_path.string()},
                       "scenario_hash " + hash + " is not that of " + file.string() + " (" +
                           out.scenario.content_hash +
                           "): the file changed, or the run had other --set values than those used here");
    }
    const auto& seed = (*summary)["seed"];
    const auto& status = (*summary)["status"];
    out.title = out.scenario.name;
    if (seed.is_number_unsigned())
      out.title += " · seed " + std::to_string(seed.get<std::uint64_t>());
    if (status.is_string()) out.title += " · " + status.get<std::string>();
  } else {
    out.title = out.scenario.name;
  }
  return out;
}

namespace {

// The what-if values of a study re-run, and the cell's values each one replaces.
std::vector<ReplacedValue> replaced_values(const std::vector<Override>& cell,
                                           const std::vector<Override>& what_if) {
  std::vector<ReplacedValue> out;
  for (const auto& w : what_if) {
    for (const auto& o : cell) {
      if (o.path == w.path) out.push_back({w.path, o.value, w.value});
    }
  }
  return out;
}

std::string what_if_text(const std::vector<Override>& what_if) {
  std::string out;
  for (const auto& o : what_if) out += (out.empty() ? "" : ", ") + o.path + "=" + o.value;
  return out;
}

}  // namespace

ReplaySource rerun_stored_trial(const StoredTrialRequest& r) {
  const ResultsDatabase db = ResultsDatabase::open_existing(r.db);
  const StoredSweep sweep = *db.sweep();
  const auto cells = db.read_cells();
  if (r.cell >= cells.size()) {
    throw InputError({r.db.string()}, "no cell " + std::to_string(r.cell) + " (the database has " +
                                          std::to_string(cells.size()) + ")");
  }
  const std::vector<TrialRecord> trials = db.read_trials();
  const TrialRecord& stored = find_trial(trials, r);
  const std::vector<Override>& cell = cells[r.cell];
  bool study = false;
  fs::path file = r.scenario;
  for (const auto& o : cell) {
    if (o.path == kStudyScenarioKey) {
      study = true;
      file = (fs::is_directory(r.scenario) ? r.scenario : r.scenario.parent_path()) / o.value;
    }
  }
  // A sweep's --set values lie beneath its cells; a study has none, so they are what-ifs on top.
  std::vector<Override> overrides = study ? std::vector<Override>{} : r.overrides;
  const std::vector<Override> what_if = study ? r.overrides : std::vector<Override>{};
  for (const auto& o : cell) {
    // A study's design keys describe the trial; its interface is the scenario file's own.
    if (o.path.starts_with("study.") || (study && o.path == "interface.type")) continue;
    overrides.push_back(o);
  }
  if (!study) {
    const Scenario base = load_scenario(file, r.overrides);
    if (base.content_hash != sweep.spec.scenario_hash) {
      throw InputError({r.db.string()}, "the sweep's scenario hash is " + sweep.spec.scenario_hash +
                                            ", " + file.string() +
                                            " with the given --set values hashes to " +
                                            base.content_hash);
    }
  }
  ReplaySource out;
  out.scenario = load_scenario(file, overrides);
  out.scenario.trial.seed = stored.seed;
  fs::create_directories(r.out);
  out.trace = r.out / "trace.csv";
  if (!what_if.empty()) {
    // The stored trial first, unrecorded: it must end as stored, whatever the what-if does.
    check_outcome(stored, Simulation(out.scenario).run(stored.seed), r);
    out.replaced = replaced_values(overrides, what_if);
    out.what_if = what_if;
    overrides.insert(overrides.end(), what_if.begin(), what_if.end());
    out.scenario = load_scenario(file, overrides);
    out.scenario.trial.seed = stored.seed;
  }
  const Simulation sim(out.scenario);
  TrialResult result;
  {
    CsvTraceWriter trace(out.trace);
    result = sim.run(stored.seed, &trace);
  }
  write_file_atomically(r.out / "summary.json", summary_json(out.scenario, result, r.version));
  if (what_if.empty()) check_outcome(stored, result, r);
  out.title = std::string(study ? "study " : "sweep ") + sweep.id + " · cell " +
              std::to_string(r.cell) + " (" + cell_text(cell) + ") · trial " +
              std::to_string(r.trial) + " · seed " + std::to_string(stored.seed);
  if (!what_if.empty()) out.title += " · what if " + what_if_text(what_if);
  return out;
}

}  // namespace telos::scenarios
