#include "telos/scenarios/study_plan.hpp"

#include <algorithm>
#include <cstdio>

#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/models/operator/operator_params.hpp"
#include "telos/scenarios/hex_id.hpp"
#include "telos/scenarios/scenario.hpp"

namespace telos::scenarios {

namespace {

// The design keys every study grid records, in this order (docs/study.md).
constexpr const char* kSubjectKey = "study.subject";
constexpr const char* kGroupKey = "study.group";
constexpr const char* kInterfaceKey = "interface.type";
constexpr const char* kStageKey = "study.stage";
constexpr const char* kTaskKey = "study.task";
constexpr const char* kScenarioKey = "study.scenario";
constexpr const char* kAssistanceKey = "assistance.estimator";
constexpr const char* kGoalKey = "operator.goal";
constexpr const char* kChangeKey = "operator.intent.change_probability";
constexpr const char* kRepetitionKey = "study.repetition";

std::uint64_t trial_seed_of(std::uint64_t study_seed, const std::string& subject,
                            const std::string& task, const std::optional<std::string>& goal,
                            std::size_t repetition) {
  const std::string key = subject + "/" + task + "/" +
                          (goal ? "goal:" + *goal : std::string("change-of-intent")) + "/" +
                          std::to_string(repetition);
  return mix64(mix64(study_seed) ^ hash_name(key)) >> 1;
}

void add_value(GridAxis* axis, const std::string& value) {
  if (std::find(axis->values.begin(), axis->values.end(), value) == axis->values.end()) {
    axis->values.push_back(value);
  }
}

}  // namespace

Scenario load_study_scenario(ScenarioFiles& files, const std::filesystem::path& path,
                             const std::vector<Override>& overrides) {
  const std::string key = path.string();
  auto file = files.find(key);
  if (!file) file = files.insert(key, std::make_shared<const ScenarioFile>(path));
  return file->scenario(overrides);
}

std::string StudyTrial::stage_name() const {
  switch (stage) {
    case StudyStage::kTraining:
      return "training";
    case StudyStage::kTeleop:
      return "teleop";
    case StudyStage::kAssisted:
      break;
  }
  return assistance;
}

std::vector<Override> StudyPlan::cell(std::size_t index, std::optional<double> beta_star,
                                      const FittedValues& fitted) const {
  const StudyTrial& t = trials.at(index);
  const Subject& s = subjects.at(t.subject);
  std::vector<Override> out = {
      {kSubjectKey, s.id},
      {kGroupKey, spec.groups[s.group].name},
      {kInterfaceKey, spec.interfaces[s.interface]},
      {kStageKey, t.stage_name()},
      {kTaskKey, t.task_name},
      {kScenarioKey, t.scenario},
      {kAssistanceKey, t.assistance},
  };
  if (t.goal) out.push_back({kGoalKey, *t.goal});
  out.push_back({kChangeKey, t.change_of_intent() ? "1" : "0"});
  out.push_back({kRepetitionKey, std::to_string(t.repetition)});
  for (auto& o : s.overrides(spec)) out.push_back(std::move(o));
  for (const auto& o : spec.settings) out.push_back(o);
  if (t.stage != StudyStage::kTraining && beta_star) {
    out.push_back({"inference.beta", format_double(*beta_star)});
    for (const auto& key : spec.training.fit) {
      if (key == "beta") continue;  // β* is the key above
      const auto it = fitted.find(key);
      if (it != fitted.end()) out.push_back({"inference." + key, format_double(it->second)});
    }
  }
  return out;
}

std::vector<Override> StudyPlan::scenario_overrides(std::size_t index,
                                                    std::optional<double> beta_star,
                                                    const FittedValues& fitted) const {
  std::vector<Override> out;
  for (auto& o : cell(index, beta_star, fitted)) {
    // study.* keys describe the trial; interface.type is the scenario file's own.
    if (o.path.rfind("study.", 0) == 0 || o.path == kInterfaceKey) continue;
    out.push_back(std::move(o));
  }
  return out;
}

Scenario StudyPlan::scenario(std::size_t trial, std::optional<double> beta_star,
                             const FittedValues& fitted) const {
  return load_study_scenario(*files, spec.directory / trials.at(trial).scenario,
                             scenario_overrides(trial, beta_star, fitted));
}

StudyPlan plan_study(const StudySpec& spec, std::shared_ptr<ScenarioFiles> files) {
  StudyPlan plan;
  plan.spec = spec;
  if (files) plan.files = std::move(files);
  plan.subjects = draw_population(spec);
  // A drawn value the operator model cannot take is the study file's error, named by subject.
  for (const auto& subject : plan.subjects) {
    const InputLocation where(spec.source);
    auto params = models::OperatorParams::profile(spec.groups[subject.group].profile, where);
    for (const auto& [key, value] : subject.params) params.set(key, value, where);
    params.validate(spec.source + ": subject " + subject.id + " (groups." +
                    spec.groups[subject.group].name + ".params: add a range)");
  }

  // Every scenario file once per interface: its goals and its content hash.
  std::string identity = spec.content_hash;
  plan.goal_names.resize(spec.interfaces.size());
  for (std::size_t i = 0; i < spec.interfaces.size(); ++i) {
    std::vector<std::string> patterns = {spec.training.scenario};
    for (const auto& t : spec.tasks) patterns.push_back(t.scenario);
    for (const auto& pattern : patterns) {
      const Scenario sc =
          load_study_scenario(*plan.files, spec.scenario_path(pattern, spec.interfaces[i]));
      const bool joystick = sc.interface == models::InterfaceKind::kJoystick;
      if ((spec.interfaces[i] == "joystick") != joystick) {
        throw InputError(InputLocation(sc.source),
                         "interface.type: the study lists this file for the " + spec.interfaces[i] +
                             " interface");
      }
      std::vector<std::string> names;
      for (const auto& g : sc.scene.goal_list()) names.push_back(g.name);
      plan.goal_names[i].push_back(std::move(names));
      identity +=
          "\n" + StudySpec::scenario_name(pattern, spec.interfaces[i]) + " " + sc.content_hash;
    }
  }

  std::vector<GridAxis> axes;
  for (const char* key : {kSubjectKey, kGroupKey, kInterfaceKey, kStageKey, kTaskKey, kScenarioKey,
                          kAssistanceKey, kGoalKey, kChangeKey, kRepetitionKey}) {
    axes.push_back({key, {}});
  }
  plan.training_trials.resize(plan.subjects.size());
  plan.test_trials.resize(plan.subjects.size());
  for (std::size_t si = 0; si < plan.subjects.size(); ++si) {
    const Subject& s = plan.subjects[si];
    const std::string& interface = spec.interfaces[s.interface];
    const auto add = [&](StudyTrial t) {
      t.subject = si;
      const std::string task_key = t.task ? t.task_name : "training";
      t.seed = trial_seed_of(spec.seed, s.id, task_key, t.goal, t.repetition);
      const std::size_t index = plan.trials.size();
      (t.stage == StudyStage::kTraining ? plan.training_trials : plan.test_trials)[si].push_back(
          index);
      plan.trials.push_back(std::move(t));
      for (const auto& o : plan.cell(index, std::nullopt)) {
        const auto it = std::find_if(axes.begin(), axes.end(),
                                     [&](const GridAxis& a) { return a.key == o.path; });
        if (it != axes.end()) add_value(&*it, o.value);
      }
    };
    const auto& training_goals = plan.goal_names[s.interface][0];
    for (std::size_t r = 0; r < spec.training.repetitions; ++r) {
      for (const auto& g : training_goals) {
        StudyTrial t;
        t.stage = StudyStage::kTraining;
        t.task_name = "training";
        t.scenario = StudySpec::scenario_name(spec.training.scenario, interface);
        t.goal = g;
        t.repetition = r;
        add(std::move(t));
      }
    }
    std::vector<std::pair<StudyStage, std::string>> stages = {{StudyStage::kTeleop, "none"}};
    for (const auto& e : spec.assisted) stages.emplace_back(StudyStage::kAssisted, e);
    for (const auto& [stage, assistance] : stages) {
      for (std::size_t k = 0; k < spec.tasks.size(); ++k) {
        StudyTrial base;
        base.stage = stage;
        base.assistance = assistance;
        base.task = k;
        base.task_name = spec.tasks[k].name;
        base.scenario = StudySpec::scenario_name(spec.tasks[k].scenario, interface);
        for (const auto& g : plan.goal_names[s.interface][1 + k]) {
          StudyTrial t = base;
          t.goal = g;
          add(std::move(t));
        }
        add(base);  // the task's change-of-intent trial
      }
    }
  }

  plan.sweep.scenario_hash = hex_id(hash_name(identity));
  for (auto& a : axes) plan.sweep.grid.add_axis(std::move(a), "study");
  plan.sweep.trials = 1;
  plan.sweep.seed = spec.seed;
  return plan;
}

}  // namespace telos::scenarios
