#include "telos/scenarios/study_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "telos/core/input_error.hpp"
#include "telos/models/inference/estimator_bank.hpp"
#include "telos/models/inference/parameter_fit.hpp"
#include "telos/models/operator/operator_params.hpp"
#include "telos/scenarios/hex_id.hpp"
#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

namespace {

constexpr std::string_view kInterfacePlaceholder = "{interface}";

ParamDistribution read_distribution(const YamlNode& node) {
  ParamDistribution d;
  if (node.is_scalar()) {
    d.kind = ParamDistribution::Kind::kFixed;
    d.a = node.as_double();
    return d;
  }
  if (!node.is_map()) node.fail("expected a number or a map {uniform|normal|lognormal: [a, b]}");
  node.expect_keys({"uniform", "normal", "lognormal", "range"});
  int kinds = 0;
  if (auto u = node.find("uniform")) {
    const auto v = u->as_doubles(2);
    if (!(v[0] <= v[1])) u->fail("expected [low, high] with low <= high");
    d = {ParamDistribution::Kind::kUniform, v[0], v[1]};
    ++kinds;
  }
  if (auto n = node.find("normal")) {
    const auto v = n->as_doubles(2);
    if (!(v[1] >= 0)) n->fail("expected [mean, sd] with sd >= 0");
    d = {ParamDistribution::Kind::kNormal, v[0], v[1]};
    ++kinds;
  }
  if (auto l = node.find("lognormal")) {
    const auto v = l->as_doubles(2);
    if (!(v[0] > 0 && v[1] >= 0)) l->fail("expected [median, sd of log] with median > 0, sd >= 0");
    d = {ParamDistribution::Kind::kLogNormal, v[0], v[1]};
    ++kinds;
  }
  if (kinds != 1) node.fail("expected exactly one of uniform, normal, lognormal");
  if (auto r = node.find("range")) {
    const auto v = r->as_doubles(2);
    if (!(v[0] <= v[1])) r->fail("expected [min, max] with min <= max");
    d.min = v[0];
    d.max = v[1];
  }
  return d;
}

// An operator model a simulated subject can follow (the `log` model replays recordings).
std::string read_population_model(const YamlNode& node) {
  return node.as_choice({"boltzmann", "submovement", "correlated"});
}

// `population: {model: M}`: every group's subjects follow M (e.g. the boltzmann population).
void read_population(const YamlNode& node, std::vector<StudyGroup>* groups) {
  if (!node.is_map()) node.fail("expected a map {model: boltzmann|submovement|correlated}");
  node.expect_keys({"model"});
  node.require_keys({"model"});
  const std::string model = read_population_model(node.at("model"));
  for (auto& g : *groups) g.model = model;
}

StudyGroup read_group(const YamlNode& node, const std::vector<std::string>& interfaces) {
  node.expect_keys({"name", "profile", "model", "subjects", "params"});
  node.require_keys({"name", "subjects"});
  StudyGroup g;
  g.name = node.at("name").as_string();
  if (g.name.empty() || g.name.find_first_of(" /") != std::string::npos) {
    node.at("name").fail("expected a non-empty name without spaces or '/'");
  }
  g.profile = node.has("profile")
                  ? node.at("profile").as_choice({"novice", "end-user", "calibrated-gamepad"})
                  : g.name;
  (void)models::OperatorParams::profile(g.profile, node.location());
  if (node.has("model")) g.model = read_population_model(node.at("model"));
  const auto subjects = node.at("subjects");
  if (!subjects.is_map()) subjects.fail("expected a map {interface: count}");
  g.counts.assign(interfaces.size(), 0);
  for (const auto& key : subjects.keys()) {
    const auto it = std::find(interfaces.begin(), interfaces.end(), key);
    if (it == interfaces.end()) subjects.at(key).fail("not one of the study's interfaces");
    const std::int64_t n = subjects.at(key).as_int();
    if (n < 0 || n > 999) subjects.at(key).fail("expected a count in [0, 999]");
    g.counts[static_cast<std::size_t>(it - interfaces.begin())] = static_cast<std::size_t>(n);
  }
  if (auto params = node.find("params")) {
    models::OperatorParams probe = models::OperatorParams::profile(g.profile, node.location());
    for (const auto& key : params->keys()) {
      const auto value = params->at(key);
      probe.set(key, 0.0, value.location());  // throws for an unknown key
      g.params.push_back({key, read_distribution(value)});
    }
  }
  return g;
}

// `training.fit`: a non-empty list of distinct parameters of RBII-2 (the estimator a subject's
// fit scores) that names beta.
std::vector<std::string> read_fit_keys(const YamlNode& node) {
  std::string known;
  for (const auto& p : models::fit_parameters()) {
    if (!p.read_by(models::EstimatorKind::kRbii2)) continue;
    known += (known.empty() ? "" : ", ") + std::string(p.key);
  }
  std::vector<std::string> keys;
  for (const auto& e : node.elements()) {
    const std::string key = e.as_string();
    const auto p = models::find_fit_parameter(key);
    if (!p || !p->read_by(models::EstimatorKind::kRbii2)) {
      e.fail((p ? "'" + key + "' is not a parameter of RBII-2, which a subject's fit scores"
                : "unknown parameter '" + key + "'") +
             "; expected one or more of: " + known);
    }
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) e.fail("parameter listed twice");
    keys.push_back(key);
  }
  if (keys.empty()) node.fail("expected a list of parameters to fit, with beta (e.g. [beta])");
  if (std::find(keys.begin(), keys.end(), "beta") == keys.end()) {
    node.fail("expected beta among the fitted parameters (beta* is every subject's fit)");
  }
  return keys;
}

void read_training(const YamlNode& t, StudyTraining* training) {
  t.expect_keys({"scenario", "repetitions", "beta_range", "iterations", "fit"});
  if (t.has("scenario")) training->scenario = t.at("scenario").as_string();
  if (t.has("repetitions")) {
    const std::int64_t r = t.at("repetitions").as_int();
    if (r < 1 || r > 100) t.at("repetitions").fail("expected a count in [1, 100]");
    training->repetitions = static_cast<std::size_t>(r);
  }
  if (t.has("beta_range")) {
    const auto v = t.at("beta_range").as_doubles(2);
    if (!(v[0] >= 0 && v[0] <= 1.0 && v[1] >= 1.0)) {
      t.at("beta_range").fail("expected [min, max] with 0 <= min <= 1 <= max");
    }
    training->annealing.beta_min = v[0];
    training->annealing.beta_max = v[1];
  }
  if (t.has("iterations")) {
    const std::int64_t n = t.at("iterations").as_int();
    if (n < 1 || n > 100000) t.at("iterations").fail("expected a count in [1, 100000]");
    training->annealing.iterations = static_cast<int>(n);
  }
  if (t.has("fit")) training->fit = read_fit_keys(t.at("fit"));
  if (t.has("beta_range") && !training->fits_beta_only()) {
    t.at("beta_range")
        .fail(
            "applies only when beta is fitted alone; with several parameters in training.fit every "
            "one is searched over its own fixed range (beta [0, 20])");
  }
}

}  // namespace

double ParamDistribution::draw(RandomStream& rng) const {
  double v = a;
  switch (kind) {
    case Kind::kFixed:
      break;
    case Kind::kUniform:
      v = rng.uniform(a, b);
      break;
    case Kind::kNormal:
      v = rng.normal(a, b);
      break;
    case Kind::kLogNormal:
      v = a * std::exp(b * rng.normal());
      break;
  }
  return std::clamp(v, min, max);
}

std::string StudySpec::scenario_name(const std::string& pattern, const std::string& interface) {
  std::string out = pattern;
  for (std::size_t at = out.find(kInterfacePlaceholder); at != std::string::npos;
       at = out.find(kInterfacePlaceholder, at + interface.size())) {
    out.replace(at, kInterfacePlaceholder.size(), interface);
  }
  return out;
}

std::filesystem::path StudySpec::scenario_path(const std::string& pattern,
                                               const std::string& interface) const {
  return (directory / scenario_name(pattern, interface)).lexically_normal();
}

bool is_study(const YamlNode& root) {
  return root.is_map() && root.has("groups") && root.has("tasks");
}

bool is_study_file(const std::filesystem::path& path) {
  return is_study(YamlNode::load_file(path));
}

StudySpec load_study(const std::filesystem::path& path, const StudyOverrides& overrides) {
  return read_study(YamlNode::load_file(path), path, overrides);
}

StudySpec read_study(const YamlNode& root, const std::filesystem::path& path,
                     const StudyOverrides& overrides) {
  if (!root.is_map()) root.fail("expected a map (a study file, docs/study.md)");
  root.expect_keys({"name", "description", "seed", "interfaces", "groups", "population", "training",
                    "tasks", "assistance", "robustness"});
  root.require_keys({"interfaces", "groups", "tasks"});
  StudySpec s;
  s.source = path.string();
  s.directory = path.parent_path();
  s.name = root.has("name") ? root.at("name").as_string() : path.stem().string();
  if (root.has("seed")) s.seed = root.at("seed").as_uint();
  for (const auto& i : root.at("interfaces").elements()) {
    const std::string name = i.as_choice({"joystick", "sip-n-puff"});
    if (std::find(s.interfaces.begin(), s.interfaces.end(), name) != s.interfaces.end()) {
      i.fail("interface listed twice");
    }
    s.interfaces.push_back(name);
  }
  if (s.interfaces.empty()) root.at("interfaces").fail("expected at least one interface");
  for (const auto& g : root.at("groups").elements()) {
    s.groups.push_back(read_group(g, s.interfaces));
    for (std::size_t k = 0; k + 1 < s.groups.size(); ++k) {
      if (s.groups[k].name == s.groups.back().name) g.at("name").fail("group name used twice");
    }
  }
  if (s.groups.empty()) root.at("groups").fail("expected at least one group");
  if (auto population = root.find("population")) read_population(*population, &s.groups);
  if (auto t = root.find("training")) read_training(*t, &s.training);
  for (const auto& t : root.at("tasks").elements()) {
    t.expect_keys({"name", "scenario"});
    t.require_keys({"name", "scenario"});
    StudyTask task{t.at("name").as_string(), t.at("scenario").as_string()};
    if (task.name.empty() || task.name == "training" ||
        task.name.find_first_of(" /") != std::string::npos) {
      t.at("name").fail("expected a name without spaces or '/', other than 'training'");
    }
    for (const auto& other : s.tasks) {
      if (other.name == task.name) t.at("name").fail("task name used twice");
    }
    s.tasks.push_back(std::move(task));
  }
  if (s.tasks.empty()) root.at("tasks").fail("expected at least one task");
  if (auto a = root.find("assistance")) {
    s.assisted.clear();
    for (const auto& e : a->elements()) {
      const std::string name = e.as_choice({"amnesic", "memory", "rbii-1", "rbii-2"});
      if (std::find(s.assisted.begin(), s.assisted.end(), name) != s.assisted.end()) {
        e.fail("estimator listed twice");
      }
      s.assisted.push_back(name);
    }
  }

  if (auto r = root.find("robustness")) {
    std::vector<std::string> group_names;
    for (const auto& g : s.groups) group_names.push_back(g.name);
    s.robustness = read_robustness(*r, group_names);
    const auto& fit = s.training.fit;
    if (r->has("kappa") && std::find(fit.begin(), fit.end(), "kappa") != fit.end()) {
      r->at("kappa").fail("kappa is fitted per subject (training.fit), which would replace it");
    }
  }

  if (overrides.seed) s.seed = *overrides.seed;
  if (overrides.subjects_per_cell) {
    for (auto& g : s.groups) {
      for (auto& c : g.counts) c = *overrides.subjects_per_cell;
    }
  }
  if (overrides.tasks) {
    if (*overrides.tasks < 1) throw InputError({"--tasks"}, "expected a count >= 1");
    if (*overrides.tasks < s.tasks.size()) s.tasks.resize(*overrides.tasks);
  }
  std::size_t subjects = 0;
  for (const auto& g : s.groups) {
    for (const auto c : g.counts) subjects += c;
  }
  if (subjects == 0) root.at("groups").fail("expected at least one subject");

  // Appended piece by piece: GCC 12 at -O3 warns (-Wrestrict) on "literal" + std::string.
  std::string identity = root.emit();
  identity += "\nseed=";
  identity += std::to_string(s.seed);
  identity += "\ntasks=";
  identity += std::to_string(s.tasks.size());
  for (const auto& g : s.groups) {
    identity += '\n';
    identity += g.name;
    for (const auto c : g.counts) {
      identity += ' ';
      identity += std::to_string(c);
    }
  }
  s.content_hash = hex_id(hash_name(identity));
  return s;
}

}  // namespace telos::scenarios
