#include "telos/scenarios/study_robustness.hpp"

#include <algorithm>
#include <chrono>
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

StudyOperatorModel read_operator(const YamlNode& node) {
  StudyOperatorModel m;
  if (node.is_scalar()) {
    m.name = node.as_string();
  } else {
    node.expect_keys({"name", "set"});
    node.require_keys({"name"});
    m.name = node.at("name").as_string();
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
      const double v = read(load_scenario(spec.scenario_path(pattern, interface)));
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

StudyRobustness read_robustness(const YamlNode& node) {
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
      r.operators.push_back(read_operator(e));
      for (std::size_t k = 0; k + 1 < r.operators.size(); ++k) {
        if (r.operators[k].name == r.operators.back().name) e.fail("operator model listed twice");
      }
    }
    if (!r.operators.empty() && !r.operators.front().settings.empty()) {
      ops->at(std::size_t{0})
          .fail("the first operator model is the scenarios' own: expected no 'set'");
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
      if (m.name == variant.value) s.settings = m.settings;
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
  s.content_hash = hex_id(hash_name(identity));
  return s;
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
  }
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const StudyVariant& v = variants[k];
    const StudyPlan variant_plan = plan_study(variant_spec(plan.spec, v));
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
