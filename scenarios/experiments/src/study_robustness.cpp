#include "telos/scenarios/study_robustness.hpp"

#include <algorithm>
#include <chrono>
#include <set>
#include <system_error>

#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/random_stream.hpp"
#include "telos/scenarios/hex_id.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_runner.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/study_tables.hpp"
#include "telos/scenarios/subject_population.hpp"

namespace telos::scenarios {

namespace {

constexpr const char* kMemoryKey = "inference.memory_cost_scale";
constexpr const char* kKappaKey = "inference.kappa";

std::vector<double> read_positive_list(const YamlNode& node) {
  std::vector<double> out;
  for (const auto& e : node.elements()) {
    const double v = e.as_positive();
    if (std::find(out.begin(), out.end(), v) != out.end()) e.fail("value listed twice");
    out.push_back(v);
  }
  return out;
}

/// `profile:` of an operator entry: one profile for every group, or a map {group: profile}.
std::vector<GroupProfile> read_profiles(const YamlNode& node,
                                        const std::vector<std::string>& groups) {
  const auto profile_of = [](const YamlNode& value) {
    return value.as_choice({"novice", "end-user", "calibrated-gamepad"});
  };
  if (node.is_scalar()) return {{"", profile_of(node)}};
  if (!node.is_map()) node.fail("expected a profile, or a map {group: profile}");
  std::vector<GroupProfile> out;
  for (const auto& group : node.keys()) {
    if (std::find(groups.begin(), groups.end(), group) == groups.end()) {
      node.at(group).fail("no group '" + group + "' in the study's groups");
    }
    out.push_back({group, profile_of(node.at(group))});
  }
  if (out.empty()) node.fail("expected a profile, or a map {group: profile}");
  return out;
}

StudyOperatorModel read_operator(const YamlNode& node, const std::vector<std::string>& groups) {
  StudyOperatorModel m;
  if (node.is_scalar()) {
    m.name = node.as_string();
  } else {
    node.expect_keys({"name", "model", "profile", "set"});
    node.require_keys({"name"});
    m.name = node.at("name").as_string();
    if (auto model = node.find("model")) {
      m.model = model->as_choice({"boltzmann", "submovement", "correlated"});
    }
    if (auto profile = node.find("profile")) m.profiles = read_profiles(*profile, groups);
    if (auto set = node.find("set")) {
      if (!set->is_map()) set->fail("expected a map {scenario.key: value}");
      for (const auto& key : set->keys()) m.settings.push_back({key, set->at(key).as_string()});
    }
  }
  if (m.name.empty() || m.name.find_first_of(" /") != std::string::npos) {
    node.fail("expected an operator model's name without spaces or '/'");
  }
  return m;
}

/// The value every scenario file of the study gives `read` (e.g. κ), if they all agree.
template <class Read>
std::optional<double> common_value(const StudyPlan& plan, Read read) {
  std::optional<double> common;
  const StudySpec& spec = plan.spec;
  for (const auto& interface : spec.interfaces) {
    std::vector<std::string> patterns = {spec.training.scenario};
    for (const auto& t : spec.tasks) patterns.push_back(t.scenario);
    for (const auto& pattern : patterns) {
      const double v =
          read(load_study_scenario(*plan.files, spec.scenario_path(pattern, interface)));
      if (common && *common != v) return std::nullopt;
      common = v;
    }
  }
  return common;
}

std::string scope_name(VariantScope scope) {
  return scope == VariantScope::kStageOne ? "stage-one" : "all-stages";
}

}  // namespace

StudyRobustness read_robustness(const YamlNode& node, const std::vector<std::string>& groups) {
  if (!node.is_map()) node.fail("expected a map {seeds, memory_cost_scale, kappa, operators}");
  node.expect_keys({"seeds", "memory_cost_scale", "kappa", "operators"});
  StudyRobustness r;
  if (auto seeds = node.find("seeds")) {
    for (const auto& e : seeds->elements()) {
      const std::uint64_t s = e.as_uint();
      if (std::find(r.seeds.begin(), r.seeds.end(), s) != r.seeds.end()) {
        e.fail("seed listed twice");
      }
      r.seeds.push_back(s);
    }
  }
  if (auto l = node.find("memory_cost_scale")) r.memory_cost_scales = read_positive_list(*l);
  if (auto k = node.find("kappa")) r.kappas = read_positive_list(*k);
  if (auto ops = node.find("operators")) {
    for (const auto& e : ops->elements()) {
      r.operators.push_back(read_operator(e, groups));
      for (std::size_t k = 0; k + 1 < r.operators.size(); ++k) {
        if (r.operators[k].name == r.operators.back().name) e.fail("operator model listed twice");
      }
      const bool first = r.operators.size() == 1;
      if (first && !r.operators.back().is_own()) {
        e.fail("the first operator model is the study's own: expected a name only");
      }
      if (!first && r.operators.back().is_own()) {
        e.fail("expected model, profile or set: what makes this operator model differ");
      }
    }
  }
  return r;
}

std::vector<StudyVariant> robustness_variants(const StudyPlan& plan) {
  const StudySpec& spec = plan.spec;
  const StudyRobustness& r = spec.robustness;
  std::vector<StudyVariant> out;
  for (const auto seed : r.seeds) {
    if (seed == spec.seed) continue;
    out.push_back(
        {"seed-" + std::to_string(seed), "seed", std::to_string(seed), VariantScope::kAllStages});
  }
  const auto add_axis = [&](const std::vector<double>& values, std::optional<double> own,
                            const char* axis, const char* prefix, VariantScope scope) {
    for (const double v : values) {
      if (own && *own == v) continue;
      const std::string text = format_double(v);
      out.push_back({std::string(prefix) + text, axis, text, scope});
    }
  };
  if (!r.memory_cost_scales.empty()) {
    add_axis(r.memory_cost_scales,
             common_value(plan, [](const Scenario& s) { return s.inference.memory_cost_scale; }),
             "memory_cost_scale", "lambda-", VariantScope::kStageOne);
  }
  if (!r.kappas.empty()) {
    add_axis(r.kappas, common_value(plan, [](const Scenario& s) { return s.inference.kappa; }),
             "kappa", "kappa-", VariantScope::kAllStages);
  }
  for (std::size_t k = 1; k < r.operators.size(); ++k) {
    out.push_back({"operator-" + r.operators[k].name, "operator", r.operators[k].name,
                   VariantScope::kAllStages});
  }
  return out;
}

StudySpec variant_spec(const StudySpec& base, const StudyVariant& variant) {
  StudySpec s = base;
  s.robustness = {};
  if (variant.axis == "seed") {
    s.seed = std::stoull(variant.value);
  } else if (variant.axis == "memory_cost_scale") {
    s.settings.push_back({kMemoryKey, variant.value});
  } else if (variant.axis == "kappa") {
    s.settings.push_back({kKappaKey, variant.value});
  } else if (variant.axis == "operator") {
    for (const auto& m : base.robustness.operators) {
      if (m.name != variant.value) continue;
      // After the subjects' own keys in every cell, so the model replaces the population's.
      if (!m.model.empty()) s.settings.push_back({"operator.model", m.model});
      for (const auto& o : m.settings) s.settings.push_back(o);
      for (const auto& p : m.profiles) {
        for (auto& g : s.groups) {
          if (p.group.empty() || p.group == g.name) g.profile = p.profile;
        }
      }
    }
  }
  if (variant.scope == VariantScope::kStageOne) s.assisted.clear();
  std::string identity = base.content_hash;
  identity += "\nvariant=";
  identity += variant.name;
  identity += "\nseed=";
  identity += std::to_string(s.seed);
  identity += "\nscope=";
  identity += scope_name(variant.scope);
  for (const auto& o : s.settings) {
    identity += '\n';
    identity += o.path;
    identity += '=';
    identity += o.value;
  }
  for (std::size_t g = 0; g < s.groups.size(); ++g) {
    if (s.groups[g].profile == base.groups[g].profile) continue;
    identity += "\nprofile:";
    identity += s.groups[g].name;
    identity += '=';
    identity += s.groups[g].profile;
  }
  s.content_hash = hex_id(hash_name(identity));
  return s;
}

void check_robustness(const StudyPlan& plan) {
  for (const auto& v : robustness_variants(plan)) {
    try {
      const StudyPlan p = plan_study(variant_spec(plan.spec, v), plan.files);
      // Each scenario file once, with its first trial's keys: the run's own keys load.
      std::set<std::string> loaded;
      for (std::size_t c = 0; c < p.trials.size(); ++c) {
        if (!loaded.insert(p.trials[c].scenario).second) continue;
        (void)p.scenario(c, 1.0);
      }
    } catch (const InputError& e) {
      throw InputError({plan.spec.source}, "robustness run " + v.name + ": " + e.what());
    }
  }
}

RobustnessReport run_robustness(const StudyPlan& plan, const std::filesystem::path& out,
                                const StudyOptions& options, const std::string& command) {
  const auto start = std::chrono::steady_clock::now();
  RobustnessReport report;
  const auto variants = robustness_variants(plan);
  std::string manifest;
  for (const auto& v : variants) {
    manifest += v.name + " " + v.axis + " " + v.value + " " + scope_name(v.scope) + "\n";
  }
  {
    auto db = ResultsDatabase::open(out / "study.db");
    const StudyTables tables(db);
    tables.set_info("robustness", manifest);
    // The study's own λ and κ, which the table's first column is at.
    const auto own = [&](auto read) {
      const auto v = common_value(plan, read);
      return v ? format_double(*v) : std::string("per-scenario");
    };
    tables.set_info("memory_cost_scale",
                    own([](const Scenario& s) { return s.inference.memory_cost_scale; }));
    tables.set_info("kappa", own([](const Scenario& s) { return s.inference.kappa; }));
    if (!plan.spec.robustness.operators.empty()) {
      tables.set_info("operator", plan.spec.robustness.operators.front().name);
    }
  }
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const StudyVariant& v = variants[k];
    const StudyPlan variant_plan = plan_study(variant_spec(plan.spec, v), plan.files);
    const std::filesystem::path dir = out / "robustness" / v.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError({dir.string()}, "cannot create the folder: " + ec.message());
    if (options.progress != nullptr) {
      std::fprintf(options.progress, "study: robustness run %zu/%zu: %s = %s (%s)\n", k + 1,
                   variants.size(), v.axis.c_str(), v.value.c_str(), scope_name(v.scope).c_str());
      std::fflush(options.progress);
    }
    auto db = ResultsDatabase::open(dir / "study.db");
    const StudyReport r = run_study(variant_plan, db, options);
    const StudyTables tables(db);
    tables.set_info("command", command);
    tables.set_info("variant", v.axis + "=" + v.value);
    ++report.runs;
    report.trials += r.total;
    report.ran += r.ran;
  }
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace telos::scenarios
