// The study: its file, its population, its plan, β* fitting per subject and the runner.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "support/input_error_text.hpp"
#include "support/source_tree.hpp"
#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/inference/beta_fit.hpp"
#include "telos/scenarios/results_database.hpp"
#include "telos/scenarios/scenario.hpp"
#include "telos/scenarios/simulation.hpp"
#include "telos/scenarios/study_plan.hpp"
#include "telos/scenarios/study_robustness.hpp"
#include "telos/scenarios/study_runner.hpp"
#include "telos/scenarios/study_spec.hpp"
#include "telos/scenarios/study_tables.hpp"
#include "telos/scenarios/subject_population.hpp"

namespace telos::scenarios {
namespace {

using ::testing::ContainsRegex;
using ::testing::HasSubstr;

std::filesystem::path paper_dir() { return telos::test::source_dir() / "scenarios" / "paper"; }

std::filesystem::path scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("telos_study_") + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A study file in `dir` whose scenarios are the paper's (absolute paths); `groups` is its
/// `groups:` section.
std::filesystem::path write_study(const std::filesystem::path& dir, const std::string& body,
                                  const std::string& name = "study.yaml") {
  const auto path = dir / name;
  std::ofstream(path) << body;
  return path;
}

/// `training_extra` is appended inside the `training:` map (e.g. ", fit: [beta, kappa]").
std::string tiny_study(const std::string& groups, const std::string& interfaces = "[joystick]",
                       int repetitions = 1, const std::string& training_extra = "") {
  const std::string p = paper_dir().string() + "/";
  return "name: tiny\nseed: 7\ninterfaces: " + interfaces + "\ntraining: {scenario: \"" + p +
         "training-{interface}.yaml\", repetitions: " + std::to_string(repetitions) +
         training_extra + "}\ntasks:\n  - {name: task1, scenario: \"" + p +
         "task1-{interface}.yaml\"}\ngroups:\n" + groups;
}

const std::string kNovices =
    "  - name: novice\n    subjects: {joystick: 2}\n    params:\n"
    "      beta_true: {lognormal: [4.0, 0.35], range: [1, 12]}\n"
    "      reaction_delay_s: {normal: [0.2, 0.04], range: [0.1, 0.4]}\n";

StudyOptions quiet(std::size_t threads) {
  StudyOptions o;
  o.threads = threads;
  o.progress = nullptr;
  return o;
}

using telos::test::error_of;

TEST(StudySpec, ThePaperStudyLoadsWithThePaperCounts) {
  const StudySpec s = load_study(paper_dir() / "study.yaml");
  EXPECT_EQ(s.interfaces, (std::vector<std::string>{"joystick", "sip-n-puff"}));
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_EQ(s.groups[0].name, "novice");
  EXPECT_EQ(s.groups[0].counts, (std::vector<std::size_t>{12, 12}));
  EXPECT_EQ(s.groups[1].name, "end-user");
  EXPECT_EQ(s.groups[1].counts, (std::vector<std::size_t>{3, 3}));
  EXPECT_EQ(s.tasks.size(), 4u);
  EXPECT_EQ(s.assisted, (std::vector<std::string>{"rbii-1", "rbii-2"}));
  // 30 subjects x (2 x 4 training + 3 stages x (2+1 + 3+1 + 4+1 + 3+1)) = 30 x 56.
  const StudyPlan plan = plan_study(s);
  EXPECT_EQ(plan.subjects.size(), 30u);
  EXPECT_EQ(plan.trials.size(), 30u * 56u);
}

TEST(StudySpec, OverridesChangeCountsTasksAndSeedAndTheHash) {
  const auto path = paper_dir() / "study.yaml";
  const StudySpec base = load_study(path);
  StudyOverrides o;
  o.seed = 3;
  o.subjects_per_cell = 2;
  o.tasks = 1;
  const StudySpec small = load_study(path, o);
  EXPECT_EQ(small.seed, 3u);
  EXPECT_EQ(small.groups[1].counts, (std::vector<std::size_t>{2, 2}));
  EXPECT_EQ(small.tasks.size(), 1u);
  EXPECT_NE(small.content_hash, base.content_hash);
  EXPECT_EQ(load_study(path).content_hash, base.content_hash);
}

TEST(StudySpec, BadFilesNameTheKeyAndLine) {
  const auto dir = scratch();
  const auto bad = [&](const std::string& body) {
    return error_of([&] { (void)load_study(write_study(dir, body)); });
  };
  EXPECT_THAT(bad(tiny_study("  - name: novice\n    subjects: {joystick: 1}\n    params:\n"
                             "      beta_tru: 3\n")),
              HasSubstr("beta_tru"));
  EXPECT_THAT(bad(tiny_study("  - name: novice\n    subjects: {joystick: 1}\n    params:\n"
                             "      beta_true: {uniform: [3, 1]}\n")),
              HasSubstr("groups[0].params.beta_true.uniform"));
  EXPECT_THAT(bad(tiny_study("  - name: novice\n    subjects: {trackball: 1}\n")),
              HasSubstr("not one of the study's interfaces"));
  EXPECT_THAT(bad(tiny_study("  - name: novice\n    subjects: {joystick: 0}\n")),
              HasSubstr("at least one subject"));
  EXPECT_THAT(bad(tiny_study(kNovices) + "colour: blue\n"), HasSubstr("colour"));
  EXPECT_EQ(bad(tiny_study(kNovices)), "");
  // A distribution that can draw a value the operator cannot take names the subject.
  const auto negative =
      write_study(dir,
                  tiny_study("  - name: novice\n    subjects: {joystick: 3}\n    params:\n"
                             "      tremor_sd: {uniform: [-2, -1]}\n"),
                  "negative.yaml");
  EXPECT_THAT(error_of([&] { (void)plan_study(load_study(negative)); }),
              HasSubstr("subject novice-joystick-01"));
}

TEST(StudySpec, GroupsNameTheirOperatorModelAndThePopulationCanReplaceIt) {
  const auto dir = scratch();
  const std::string groups =
      "  - name: novice\n    profile: calibrated-gamepad\n    model: submovement\n"
      "    subjects: {joystick: 2}\n    params:\n"
      "      aim_noise_fraction: {lognormal: [0.1, 0.4], range: [0.01, 0.5]}\n"
      "  - name: end-user\n    subjects: {joystick: 1}\n";
  const StudySpec own = load_study(write_study(dir, tiny_study(groups)));
  EXPECT_EQ(own.groups[0].model, "submovement");
  EXPECT_EQ(own.groups[0].profile, "calibrated-gamepad");
  EXPECT_EQ(own.groups[1].model, "");  // the scenario files' own operator model
  const auto subjects = draw_population(own);
  const auto o = subjects.front().overrides(own);
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].path, "operator.profile");
  EXPECT_EQ(o[0].value, "calibrated-gamepad");
  EXPECT_EQ(o[1].path, "operator.model");
  EXPECT_EQ(o[1].value, "submovement");
  EXPECT_EQ(o[2].path, "operator.params.aim_noise_fraction");
  EXPECT_EQ(subjects.back().overrides(own).size(), 1u);  // end-user: its profile only

  // `population.model` replaces every group's model; the drawn parameters stay the same.
  const StudySpec boltzmann = load_study(
      write_study(dir, tiny_study(groups) + "population: {model: boltzmann}\n", "b.yaml"));
  for (const auto& g : boltzmann.groups) EXPECT_EQ(g.model, "boltzmann");
  const auto same = draw_population(boltzmann);
  ASSERT_EQ(same.size(), subjects.size());
  for (std::size_t i = 0; i < same.size(); ++i) EXPECT_EQ(same[i].params, subjects[i].params);
  EXPECT_EQ(same.front().overrides(boltzmann)[1].value, "boltzmann");
  EXPECT_NE(boltzmann.content_hash, own.content_hash);

  const auto bad = [&](const std::string& body) {
    return error_of([&] { (void)load_study(write_study(dir, body, "bad.yaml")); });
  };
  EXPECT_THAT(
      bad(tiny_study("  - name: novice\n    model: tremble\n    subjects: {joystick: 1}\n")),
      ContainsRegex("bad\\.yaml:[0-9]+:[0-9]+: groups\\[0\\]\\.model: .*submovement"));
  EXPECT_THAT(bad(tiny_study("  - name: novice\n    model: log\n    subjects: {joystick: 1}\n")),
              HasSubstr("groups[0].model"));
  EXPECT_THAT(bad(tiny_study(kNovices) + "population: {modle: boltzmann}\n"),
              HasSubstr("population.modle"));
  EXPECT_THAT(bad(tiny_study(kNovices) + "population: boltzmann\n"),
              ContainsRegex("population: expected a map"));
  EXPECT_THAT(bad(tiny_study(kNovices) + "population: {}\n"), HasSubstr("model"));
}

RC_GTEST_PROP(SubjectPopulation, ThePaperPopulationIsTheSameForTheSameSeed, (std::uint32_t seed)) {
  // Determinism: the same study file and seed draw the same subjects, and the boltzmann
  // population draws exactly the subjects of the calibrated one (only the model differs).
  StudyOverrides seeded;
  seeded.seed = seed;
  const StudySpec spec = load_study(paper_dir() / "study.yaml", seeded);
  const auto a = draw_population(spec);
  RC_ASSERT(a == draw_population(load_study(paper_dir() / "study.yaml", seeded)));
  StudySpec boltzmann = spec;
  for (auto& g : boltzmann.groups) g.model = "boltzmann";
  const auto b = draw_population(boltzmann);
  RC_ASSERT(a == b);
  for (const auto& s : a) {
    RC_ASSERT(s.overrides(spec)[1].value != "boltzmann");
    RC_ASSERT(s.overrides(boltzmann)[1].value == "boltzmann");
  }
}

TEST(StudySpec, TrainingFitDefaultsToBetaAndBadListsAreLocatedErrors) {
  const auto dir = scratch();
  EXPECT_EQ(load_study(write_study(dir, tiny_study(kNovices))).training.fit,
            (std::vector<std::string>{"beta"}));
  const auto fit_of = [&](const std::string& extra) {
    return load_study(write_study(dir, tiny_study(kNovices, "[joystick]", 1, extra))).training.fit;
  };
  EXPECT_EQ(fit_of(", fit: [switch_rate_hz, beta, window_s]"),
            (std::vector<std::string>{"switch_rate_hz", "beta", "window_s"}));
  const auto bad = [&](const std::string& extra, const std::string& tail = "") {
    return error_of([&] {
      (void)load_study(write_study(dir, tiny_study(kNovices, "[joystick]", 1, extra) + tail));
    });
  };
  // Each names the file, line and column of the offending node, and its key path.
  const std::string at = "study\\.yaml:[0-9]+:[0-9]+: ";
  EXPECT_THAT(bad(", fit: [beta, gamma]"), ContainsRegex(at + "training\\.fit\\[1\\]: unknown "
                                                              "parameter 'gamma'; expected one or "
                                                              "more of: beta, switch_rate_hz"));
  EXPECT_THAT(bad(", fit: [beta, memory_cost_scale]"),
              ContainsRegex(at + "training\\.fit\\[1\\]: 'memory_cost_scale' is not a parameter "
                                 "of RBII-2, which a subject's fit scores; expected one or more "
                                 "of: beta, switch_rate_hz, kappa, window_s, idle_action_weight, "
                                 "idle_switch_scale, progress_beta$"));
  EXPECT_THAT(bad(", fit: [beta, kappa, beta]"),
              ContainsRegex(at + "training\\.fit\\[2\\]: parameter listed twice"));
  EXPECT_THAT(bad(", fit: []"), ContainsRegex(at + "training\\.fit: expected a list"));
  EXPECT_THAT(bad(", fit: [kappa]"), ContainsRegex(at + "training\\.fit: expected beta among"));
  EXPECT_THAT(bad(", fit: beta"), ContainsRegex(at + "training\\.fit: "));
  EXPECT_THAT(bad(", fit: [beta, kappa], beta_range: [0, 5]"),
              ContainsRegex(at + "training\\.beta_range: applies only when beta is fitted alone"));
  EXPECT_THAT(bad(", fit: [beta, kappa]", "robustness: {kappa: [1, 2]}\n"),
              ContainsRegex(at + "robustness\\.kappa: kappa is fitted per subject"));
  // β alone with its own range is the one-parameter search, as without the key.
  EXPECT_EQ(bad(", fit: [beta], beta_range: [0, 5]"), "");
}

TEST(ParamDistribution, DrawsAreClippedAndFixedValuesDrawNothing) {
  RandomStream rng(5);
  const RandomStream copy = rng;
  ParamDistribution fixed{ParamDistribution::Kind::kFixed, 0.25};
  EXPECT_EQ(fixed.draw(rng), 0.25);
  RandomStream untouched = copy;
  EXPECT_EQ(rng.next_u64(), untouched.next_u64());
  // A normal of s.d. 100 around 0 clipped to [0.1, 0.4] lands on the bounds most of the time.
  ParamDistribution wide{ParamDistribution::Kind::kNormal, 0.0, 100.0, 0.1, 0.4};
  for (int i = 0; i < 50; ++i) {
    const double v = wide.draw(rng);
    EXPECT_GE(v, 0.1);
    EXPECT_LE(v, 0.4);
  }
  // A log-normal with s.d. 0 is its median.
  ParamDistribution median{ParamDistribution::Kind::kLogNormal, 4.0, 0.0};
  EXPECT_DOUBLE_EQ(median.draw(rng), 4.0);
}

RC_GTEST_PROP(SubjectPopulation, ASubjectDoesNotDependOnOtherSubjectsOrCounts,
              (std::uint32_t seed, std::uint8_t a, std::uint8_t b)) {
  StudyOverrides seeded;
  seeded.seed = seed;
  StudySpec spec = load_study(paper_dir() / "study.yaml", seeded);
  const Subject s = draw_subject(spec, 0, 1, 2);
  spec.groups[0].counts = {static_cast<std::size_t>(a % 5) + 2, 3};
  spec.groups[1].counts = {static_cast<std::size_t>(b % 4), 1};
  spec.groups[1].params.clear();
  const auto population = draw_population(spec);
  const auto it = std::find_if(population.begin(), population.end(),
                               [&](const Subject& x) { return x.id == s.id; });
  RC_ASSERT(it != population.end());
  RC_ASSERT(*it == s);
}

TEST(SubjectPopulation, IdsAreUniqueAndParametersVaryAndStayInRange) {
  const StudySpec spec = load_study(paper_dir() / "study.yaml");
  const auto population = draw_population(spec);
  std::set<std::string> ids;
  std::set<double> betas;
  for (const auto& s : population) {
    ids.insert(s.id);
    // 5 of every model and 10 of the calibrated correlated one for the novices (its gain and
    // magnitude noise among them); the end users keep their profile's gain and magnitude noise
    ASSERT_EQ(s.params.size(), s.group == 0 ? 15u : 13u);
    EXPECT_EQ(s.params[0].first, "beta_true");
    betas.insert(s.params[0].second);
    const double lo = spec.groups[s.group].params[0].distribution.min;
    const double hi = spec.groups[s.group].params[0].distribution.max;
    EXPECT_GE(s.params[0].second, lo);
    EXPECT_LE(s.params[0].second, hi);
  }
  EXPECT_EQ(ids.size(), 30u);
  EXPECT_EQ(betas.size(), 30u);
  EXPECT_EQ(population.front().id, "novice-joystick-01");
  EXPECT_EQ(population.back().id, "end-user-sip-n-puff-03");
  const auto o = population.front().overrides(spec);
  EXPECT_EQ(o[0].path, "operator.profile");
  EXPECT_EQ(o[1].path, "operator.model");
  EXPECT_EQ(o[1].value, "correlated");
  EXPECT_EQ(o[2].path, "operator.params.beta_true");
  EXPECT_EQ(std::stod(o[2].value), population.front().params[0].second);
}

TEST(StudyPlan, TrialsArePairedAcrossStagesAndCellsAreReplayable) {
  const auto dir = scratch();
  const StudyPlan plan = plan_study(load_study(write_study(dir, tiny_study(kNovices))));
  // Per subject: 4 training trials, then 3 stages x (2 goals + 1 change of intent).
  ASSERT_EQ(plan.trials.size(), 2u * (4u + 9u));
  const auto& t = plan.test_trials[0];
  ASSERT_EQ(t.size(), 9u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(plan.trials[t[k]].seed, plan.trials[t[3 + k]].seed);  // teleop vs rbii-1
    EXPECT_EQ(plan.trials[t[k]].seed, plan.trials[t[6 + k]].seed);  // teleop vs rbii-2
  }
  EXPECT_TRUE(plan.trials[t[2]].change_of_intent());
  EXPECT_NE(plan.trials[t[0]].seed, plan.trials[t[1]].seed);
  EXPECT_NE(plan.trials[t[0]].seed, plan.trials[plan.test_trials[1][0]].seed);
  const auto ov = plan.scenario_overrides(t[8], 2.5);
  const auto has = [&](const std::string& k, const std::string& v) {
    return std::any_of(ov.begin(), ov.end(),
                       [&](const Override& o) { return o.path == k && o.value == v; });
  };
  EXPECT_TRUE(has("assistance.estimator", "rbii-2"));
  EXPECT_TRUE(has("operator.intent.change_probability", "1"));
  EXPECT_TRUE(has("inference.beta", "2.5"));
  EXPECT_TRUE(has("operator.profile", "novice"));
  for (const auto& o : ov) EXPECT_NE(o.path.rfind("study.", 0), 0u) << o.path;
  // Every cell's scenario overrides load.
  for (std::size_t c = 0; c < plan.trials.size(); ++c) {
    EXPECT_NO_THROW((void)load_scenario(plan.spec.directory / plan.trials[c].scenario,
                                        plan.scenario_overrides(c, 1.5)));
  }
}

TEST(StudyRunner, CapturedStepsScoreExactlyWhatRbii2Scored) {
  // A captured trial's features, fed to BetaObjective at the trial's β, give bit for bit the
  // trial's own rbii-2 log-loss: what β fitting sees is what the estimator saw.
  const Simulation sim(load_scenario(paper_dir() / "task1-joystick.yaml",
                                     {{"operator.goal", "bottle_left"},
                                      {"inference.beta", "2.5"},
                                      {"operator.intent.change_probability", "1"}}));
  const CapturedTrial c = run_captured(sim, 11);
  const TrialResult plain = sim.run(11);
  EXPECT_EQ(c.result.metric_list(), plain.metric_list());
  ASSERT_GT(c.features.size(), 10u);
  ASSERT_EQ(c.features.size(), c.labels.size());
  EXPECT_NE(c.labels.front(), c.labels.back()) << "the intent changed";
  models::BetaObjective objective(sim.scenario().inference, 2);
  objective.begin_trajectory();
  for (std::size_t k = 0; k < c.features.size(); ++k)
    objective.add_step(c.features[k], c.labels[k]);
  const auto metrics = c.result.metric_list();
  const auto it = std::find_if(metrics.begin(), metrics.end(),
                               [](const auto& m) { return m.first == "rbii-2.log_loss"; });
  ASSERT_NE(it, metrics.end());
  EXPECT_EQ(objective.mean_log_loss(2.5), it->second);
}

TEST(StudyRunner, BetaStarUsesOnlyTheSubjectsOwnTrainingLogs) {
  const auto dir = scratch();
  const StudyPlan a = plan_study(load_study(write_study(dir, tiny_study(kNovices), "a.yaml")));
  // Another subject added to the group, another group with other parameters: subject 1 is the
  // same person with the same training trials, so its β* is bit for bit the same.
  const std::string more =
      "  - name: novice\n    subjects: {joystick: 3}\n    params:\n"
      "      beta_true: {lognormal: [4.0, 0.35], range: [1, 12]}\n"
      "      reaction_delay_s: {normal: [0.2, 0.04], range: [0.1, 0.4]}\n"
      "  - name: end-user\n    subjects: {joystick: 1}\n    params:\n"
      "      beta_true: 0.5\n";
  const StudyPlan b = plan_study(load_study(write_study(dir, tiny_study(more), "b.yaml")));
  ASSERT_EQ(a.subjects[1].id, b.subjects[1].id);
  ASSERT_EQ(a.subjects[1], b.subjects[1]);
  const SubjectFit fa = fit_subject(a, 1);
  const SubjectFit fb = fit_subject(b, 1);
  EXPECT_EQ(fa, fb);
  EXPECT_GE(fa.beta_star, 0.0);
  EXPECT_LE(fa.beta_star, 20.0);
  EXPECT_LE(fa.fit_log_loss, fa.default_log_loss);
  EXPECT_EQ(fa.trajectories, 4u);
  // ... and a different subject (other parameters, other trials) fits a different β*.
  EXPECT_NE(fit_subject(a, 0).beta_star, fa.beta_star);
}

const std::string kOneNovice =
    "  - name: novice\n    subjects: {joystick: 1}\n    params:\n"
    "      beta_true: {lognormal: [4.0, 0.35], range: [1, 12]}\n";

const std::string kRobustness =
    "robustness:\n  seeds: [7, 8]\n  memory_cost_scale: [100, 30]\n  kappa: [2, 4]\n"
    "  operators: [boltzmann, {name: other, set: {operator.params.tremor_sd: 0.05}}]\n";

TEST(StudyRobustness, TheSectionIsReadAndBadEntriesNameTheKey) {
  const auto dir = scratch();
  const StudySpec s = load_study(write_study(dir, tiny_study(kOneNovice) + kRobustness));
  EXPECT_EQ(s.robustness.seeds, (std::vector<std::uint64_t>{7, 8}));
  EXPECT_EQ(s.robustness.memory_cost_scales, (std::vector<double>{100, 30}));
  EXPECT_EQ(s.robustness.kappas, (std::vector<double>{2, 4}));
  ASSERT_EQ(s.robustness.operators.size(), 2u);
  EXPECT_EQ(s.robustness.operators[1].settings[0].path, "operator.params.tremor_sd");
  const auto bad = [&](const std::string& section) {
    return error_of(
        [&] { (void)load_study(write_study(dir, tiny_study(kOneNovice) + section, "bad.yaml")); });
  };
  EXPECT_THAT(bad("robustness: {lambda: [1]}\n"), HasSubstr("lambda"));
  EXPECT_THAT(bad("robustness: {kappa: [2, 2]}\n"), HasSubstr("robustness.kappa[1]"));
  EXPECT_THAT(bad("robustness: {kappa: [0]}\n"), HasSubstr("robustness.kappa[0]"));
  EXPECT_THAT(bad("robustness: {seeds: [1, 1]}\n"), HasSubstr("seed listed twice"));
  EXPECT_THAT(bad("robustness: {operators: [{name: x, set: {operator.goal: a}}]}\n"),
              HasSubstr("the study's own"));
}

TEST(StudyRobustness, VariantsLeaveOutTheStudysOwnSettingAndLambdaStopsAfterStageOne) {
  const auto dir = scratch();
  const StudyPlan plan =
      plan_study(load_study(write_study(dir, tiny_study(kOneNovice) + kRobustness)));
  const auto variants = robustness_variants(plan);
  std::vector<std::string> names;
  for (const auto& v : variants) names.push_back(v.name);
  // Seed 7, λ = 100 and κ = 2 are the study's own (its seed; the scenarios' defaults).
  EXPECT_EQ(names, (std::vector<std::string>{"seed-8", "lambda-30", "kappa-4", "operator-other"}));
  EXPECT_EQ(variants[1].scope, VariantScope::kStageOne);
  EXPECT_EQ(variants[2].scope, VariantScope::kAllStages);
  std::set<std::string> hashes = {plan.spec.content_hash};
  for (const auto& v : variants) hashes.insert(variant_spec(plan.spec, v).content_hash);
  EXPECT_EQ(hashes.size(), 5u);
  const StudyPlan lambda = plan_study(variant_spec(plan.spec, variants[1]));
  for (const auto& t : lambda.trials) EXPECT_NE(t.stage, StudyStage::kAssisted);
  const auto cell = lambda.cell(lambda.test_trials[0][0], 2.0);
  EXPECT_TRUE(std::any_of(cell.begin(), cell.end(), [](const Override& o) {
    return o.path == "inference.memory_cost_scale" && o.value == "30";
  }));
  // A seed run draws other trial seeds; a λ run keeps them (its trials pair with the study's).
  const StudyPlan seed = plan_study(variant_spec(plan.spec, variants[0]));
  EXPECT_NE(seed.trials[0].seed, plan.trials[0].seed);
  EXPECT_EQ(lambda.trials[0].seed, plan.trials[0].seed);
}

const std::string kOperators =
    "robustness:\n  operators:\n    - boltzmann\n"
    "    - {name: cal, model: submovement, profile: {novice: calibrated-gamepad}}\n"
    "    - {name: corr, model: correlated, profile: end-user}\n";

TEST(StudyRobustness, OperatorModelsNameAModelAndGroupProfilesAndBadOnesNameTheKey) {
  const auto dir = scratch();
  const StudySpec s = load_study(write_study(dir, tiny_study(kOneNovice) + kOperators));
  ASSERT_EQ(s.robustness.operators.size(), 3u);
  EXPECT_TRUE(s.robustness.operators[0].is_own());
  const StudyOperatorModel& cal = s.robustness.operators[1];
  EXPECT_EQ(cal.model, "submovement");
  ASSERT_EQ(cal.profiles.size(), 1u);
  EXPECT_EQ(cal.profiles[0].group, "novice");
  EXPECT_EQ(cal.profiles[0].profile, "calibrated-gamepad");
  EXPECT_EQ(s.robustness.operators[2].profiles[0].group, "");  // one profile: every group
  const auto bad = [&](const std::string& entry) {
    return error_of([&] {
      (void)load_study(write_study(
          dir, tiny_study(kOneNovice) + "robustness:\n  operators: [boltzmann, " + entry + "]\n",
          "bad.yaml"));
    });
  };
  const std::string at = "bad\\.yaml:[0-9]+:[0-9]+: robustness\\.operators\\[1\\]";
  EXPECT_THAT(bad("{name: x, model: log}"), ContainsRegex(at + "\\.model: expected"));
  EXPECT_THAT(bad("{name: x, profile: {expert: novice}}"),
              ContainsRegex(at + "\\.profile\\.expert: no group 'expert'"));
  EXPECT_THAT(bad("{name: x, profile: pro}"), ContainsRegex(at + "\\.profile: expected"));
  EXPECT_THAT(bad("{name: x}"), ContainsRegex(at + ": expected model, profile or set"));
  EXPECT_THAT(bad("boltzmann"), HasSubstr("listed twice"));
}

/// Stage-one metrics of `db`'s trials, by cell: name -> value.
std::map<std::size_t, std::map<std::string, double>> stage_one(const ResultsDatabase& db,
                                                               const StudyPlan& plan) {
  std::map<std::size_t, std::map<std::string, double>> out;
  for (const auto& r : db.read_trials()) {
    if (plan.trials[r.cell].stage != StudyStage::kTeleop) continue;
    for (const auto& [name, value] : r.metrics) out[r.cell][name] = value;
  }
  return out;
}

TEST(StudyRobustness, StageOneMovesAlikeUnderEveryLambdaAndKappaAndOnlyTheirEstimatorsChange) {
  // Why the λ x κ grid can combine runs: stage one is unassisted, so λ changes only the
  // memory-based estimator's figures and κ only RBII-1's and RBII-2's.
  const auto dir = scratch();
  const StudyPlan plan =
      plan_study(load_study(write_study(dir, tiny_study(kOneNovice) + kRobustness)));
  const auto variants = robustness_variants(plan);
  const auto run = [&](const StudyPlan& p, const std::string& name) {
    auto db = ResultsDatabase::open(dir / name);
    (void)run_study(p, db, quiet(2));
    return stage_one(db, p);
  };
  const auto base = run(plan, "base.db");
  const auto lambda = run(plan_study(variant_spec(plan.spec, variants[1])), "lambda.db");
  const auto kappa = run(plan_study(variant_spec(plan.spec, variants[2])), "kappa.db");
  ASSERT_EQ(base.size(), 3u);  // task 1: 2 goals + change of intent
  int memory_moved = 0;
  int rbii_moved = 0;
  for (const auto& [cell, metrics] : base) {
    for (const auto& [name, value] : metrics) {
      const bool memory = name.rfind("memory.", 0) == 0;
      const bool rbii = name.rfind("rbii-", 0) == 0;
      const double l = lambda.at(cell).at(name);
      const double k = kappa.at(cell).at(name);
      if (!memory) {
        EXPECT_TRUE(l == value || (std::isnan(l) && std::isnan(value))) << name;
      }
      if (!rbii) {
        EXPECT_TRUE(k == value || (std::isnan(k) && std::isnan(value))) << name;
      }
      memory_moved += memory && l != value;
      rbii_moved += rbii && k != value;
    }
  }
  EXPECT_GT(memory_moved, 0);
  EXPECT_GT(rbii_moved, 0);
}

TEST(StudyRobustness, RunsAreListedInTheStudyAndAResumeRunsOnlyTraining) {
  const auto dir = scratch();
  const StudyPlan plan = plan_study(load_study(
      write_study(dir, tiny_study(kOneNovice) + "robustness: {memory_cost_scale: [30]}\n")));
  {
    auto db = ResultsDatabase::open(dir / "study.db");
    (void)run_study(plan, db, quiet(2));
  }
  const auto first = run_robustness(plan, dir, quiet(2), "cmd");
  EXPECT_EQ(first.runs, 1u);
  EXPECT_EQ(first.trials, 4u + 3u);  // training (1 x 4 goals) and stage one (2 goals + change)
  EXPECT_EQ(first.ran, 7u);
  const auto again = run_robustness(plan, dir, quiet(1), "cmd");
  EXPECT_EQ(again.ran, 4u);  // training only: the stored stages are kept
  auto db = ResultsDatabase::open(dir / "study.db");
  EXPECT_THAT(StudyTables(db).dump(),
              HasSubstr("study_info|robustness|lambda-30 memory_cost_scale 30 stage-one\n"));
  auto variant = ResultsDatabase::open(dir / "robustness" / "lambda-30" / "study.db");
  EXPECT_EQ(variant.trial_count(), 7u);
  EXPECT_THAT(StudyTables(variant).dump(), HasSubstr("memory_cost_scale=30"));
}

TEST(StudyRobustness, AnOperatorRunGivesEveryTrialItsModelAndTheGroupsItsProfile) {
  const auto dir = scratch();
  const StudyPlan plan =
      plan_study(load_study(write_study(dir, tiny_study(kOneNovice) + kOperators)));
  const auto variants = robustness_variants(plan);
  ASSERT_EQ(variants.size(), 2u);
  EXPECT_EQ(variants[0].name, "operator-cal");
  EXPECT_EQ(variants[0].scope, VariantScope::kAllStages);
  EXPECT_NO_THROW(check_robustness(plan));
  // A key the scenarios cannot take is the study file's error before anything runs.
  const StudyPlan bad = plan_study(load_study(write_study(
      dir,
      tiny_study(kOneNovice) +
          "robustness:\n  operators: [boltzmann, {name: shaky, set: {operator.params.tremor_sd: "
          "-1}}]\n",
      "bad.yaml")));
  EXPECT_THAT(error_of([&] { check_robustness(bad); }),
              ContainsRegex("bad\\.yaml: robustness run operator-shaky: .*tremor_sd: expected"));
  const StudySpec spec = variant_spec(plan.spec, variants[0]);
  EXPECT_NE(spec.content_hash, plan.spec.content_hash);
  EXPECT_NE(spec.content_hash, variant_spec(plan.spec, variants[1]).content_hash);
  const StudyPlan cal = plan_study(spec);
  ASSERT_EQ(cal.trials.size(), plan.trials.size());
  for (std::size_t c = 0; c < cal.trials.size(); ++c) {
    EXPECT_EQ(cal.trials[c].seed, plan.trials[c].seed);  // the same subjects and trials
    const auto ov = cal.scenario_overrides(c, 2.0);
    const auto value_of = [&](const std::string& key) {
      std::string v;
      for (const auto& o : ov) {
        if (o.path == key) v = o.value;  // the last one is the one that counts
      }
      return v;
    };
    EXPECT_EQ(value_of("operator.model"), "submovement");
    EXPECT_EQ(value_of("operator.profile"), "calibrated-gamepad");
    EXPECT_EQ(value_of("operator.params.beta_true"),
              format_double(plan.subjects[0].params[0].second));  // the drawn value stays
  }
  // The model reaches the simulation: the operator moves otherwise, so stage one differs.
  auto base_db = ResultsDatabase::open(dir / "base.db");
  (void)run_study(plan, base_db, quiet(2));
  auto cal_db = ResultsDatabase::open(dir / "cal.db");
  (void)run_study(cal, cal_db, quiet(2));
  const auto base = stage_one(base_db, plan);
  const auto moved = stage_one(cal_db, cal);
  ASSERT_EQ(base.size(), moved.size());
  int differ = 0;
  for (const auto& [cell, metrics] : base)
    differ += metrics.at("task.time_s") != moved.at(cell).at("task.time_s");
  EXPECT_EQ(differ, static_cast<int>(base.size()));
}

TEST(StudyRunner, OneAndTwoThreadsStoreTheSameStudyAndAResumeRunsNothing) {
  const auto dir = scratch();
  const std::string one_subject =
      "  - name: novice\n    subjects: {joystick: 2}\n    params:\n"
      "      beta_true: {lognormal: [4.0, 0.35], range: [1, 12]}\n";
  const StudyPlan plan = plan_study(load_study(write_study(dir, tiny_study(one_subject))));
  std::string dumps[2];
  for (int threads = 1; threads <= 2; ++threads) {
    auto db = ResultsDatabase::open(dir / ("t" + std::to_string(threads) + ".db"));
    const auto report = run_study(plan, db, quiet(static_cast<std::size_t>(threads)));
    EXPECT_EQ(report.total, 26u);
    EXPECT_EQ(report.ran, 26u);
    EXPECT_EQ(db.trial_count(), 26u);
    dumps[threads - 1] = db.dump() + StudyTables(db).dump();
  }
  EXPECT_EQ(dumps[0], dumps[1]);
  EXPECT_THAT(dumps[0], HasSubstr("cross_log_loss|novice-joystick-01|novice-joystick-02|"));
  EXPECT_THAT(dumps[0], HasSubstr("|inference.beta|"));
  // A rerun on the same database: training again (8 trials), nothing else, nothing added.
  auto db = ResultsDatabase::open(dir / "t1.db");
  const auto again = run_study(plan, db, quiet(2));
  EXPECT_EQ(again.ran, 8u);
  EXPECT_EQ(again.already_done, 2u);
  EXPECT_EQ(db.dump() + StudyTables(db).dump(), dumps[0]);
  // The own-β* entry of the cross matrix is the subject's mean stage-one rbii-2 log-loss.
  double sum = 0.0;
  int n = 0;
  for (const auto& r : db.read_trials()) {
    if (plan.trials[r.cell].stage != StudyStage::kTeleop || plan.trials[r.cell].subject != 0) {
      continue;
    }
    for (const auto& [name, value] : r.metrics) {
      if (name == "rbii-2.log_loss") {
        sum += value;
        ++n;
      }
    }
  }
  ASSERT_EQ(n, 3);
  const std::string own = "cross_log_loss|novice-joystick-01|novice-joystick-01|";
  const auto at = dumps[0].find(own);
  ASSERT_NE(at, std::string::npos);
  const std::string rest = dumps[0].substr(at + own.size());
  const std::string loss =
      rest.substr(rest.find('|') + 1, rest.find('|', rest.find('|') + 1) - rest.find('|') - 1);
  EXPECT_NEAR(std::stod(loss), sum / n, 1e-12);
  // A study cut short in subject 2's stages (its cross row and some of its trials missing)
  // resumes to the same rows.
  {
    auto cut = ResultsDatabase::open(dir / "t2.db");
    const std::string last = std::to_string(plan.test_trials[1][4]);
    const std::vector<std::string> cuts = {
        "DELETE FROM cross_log_loss WHERE subject = 'novice-joystick-02'",
        "DELETE FROM metrics WHERE cell >= " + last, "DELETE FROM trials WHERE cell >= " + last};
    for (const auto& sql : cuts) {
      ASSERT_EQ(sqlite3_exec(cut.connection(), sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
    }
    ASSERT_LT(cut.trial_count(), 26u);
    const auto resumed = run_study(plan, cut, quiet(2));
    EXPECT_EQ(resumed.already_done, 1u);
    EXPECT_EQ(resumed.ran, 8u + 9u);
    EXPECT_EQ(cut.dump() + StudyTables(cut).dump(), dumps[0]);
  }
  // A database of another study is refused before anything runs.
  const StudyPlan other = plan_study(load_study(write_study(dir, tiny_study(kNovices), "o.yaml")));
  EXPECT_THAT(error_of([&] { (void)run_study(other, db, quiet(1)); }),
              HasSubstr("not this study's"));
}

TEST(StudyRunner, TwoFittedParametersAreStoredPerSubjectAppliedInStageTwoAndReplay) {
  const auto dir = scratch();
  const StudyPlan plan = plan_study(load_study(
      write_study(dir, tiny_study(kNovices, "[joystick]", 1, ", fit: [beta, switch_rate_hz]"))));
  ASSERT_EQ(plan.spec.training.fit, (std::vector<std::string>{"beta", "switch_rate_hz"}));
  std::string dumps[2];
  for (int threads = 1; threads <= 2; ++threads) {
    auto db = ResultsDatabase::open(dir / ("t" + std::to_string(threads) + ".db"));
    EXPECT_EQ(run_study(plan, db, quiet(static_cast<std::size_t>(threads))).ran, 26u);
    dumps[threads - 1] = db.dump() + StudyTables(db).dump();
  }
  EXPECT_EQ(dumps[0], dumps[1]);
  auto db = ResultsDatabase::open(dir / "t1.db");
  const StudyTables tables(db);
  std::map<std::size_t, TrialRecord> stored;
  for (auto& r : db.read_trials()) stored.emplace(r.cell, std::move(r));
  std::set<double> rates;
  int changed = 0;  // stage-two trials whose RBII-2 log-loss the fitted switch rate changed
  for (std::size_t si = 0; si < plan.subjects.size(); ++si) {
    const std::string& id = plan.subjects[si].id;
    // The fit is the subject's alone and repeats; both values are stored for the subject.
    const SubjectFit fit = fit_subject(plan, si);
    ASSERT_EQ(fit.parameters.size(), 1u);
    const double h = fit.parameters.at("switch_rate_hz");
    rates.insert(h);
    EXPECT_GE(h, 0.0);
    EXPECT_LE(h, 2.0);
    EXPECT_GE(fit.beta_star, 0.0);
    EXPECT_LE(fit.beta_star, 20.0);
    EXPECT_EQ(fit.trajectories, 4u);
    ASSERT_EQ(tables.read_subject(id), fit);
    EXPECT_THAT(dumps[0],
                HasSubstr("subject_fit|" + id + "|switch_rate_hz|" + format_double(h) + "\n"));
    // Stages one and two run with both fitted values; training with the file's.
    for (const std::size_t c : plan.test_trials[si]) {
      const auto ov = plan.scenario_overrides(c, fit.beta_star, fit.parameters);
      const Scenario sc = load_scenario(plan.spec.directory / plan.trials[c].scenario, ov);
      EXPECT_EQ(sc.inference.beta, fit.beta_star);
      ASSERT_TRUE(sc.inference.switch_rate_hz.has_value());
      EXPECT_EQ(*sc.inference.switch_rate_hz, h);
      const auto cell = plan.cell(c, fit.beta_star, fit.parameters);
      ASSERT_EQ(cell.back().path, "inference.switch_rate_hz");
      EXPECT_THAT(dumps[0],
                  HasSubstr("cells|" + std::to_string(c) + "|" + std::to_string(cell.size() - 1) +
                            "|inference.switch_rate_hz|" + format_double(h) + "\n"));
      if (plan.trials[c].stage != StudyStage::kAssisted) continue;
      // ... and a stored stage-two trial is exactly that scenario run with its seed.
      const auto rerun = Simulation(sc).run(plan.trials[c].seed).metric_list();
      const auto& metrics = stored.at(c).metrics;
      ASSERT_EQ(rerun.size(), metrics.size());
      for (std::size_t k = 0; k < rerun.size(); ++k) {
        EXPECT_EQ(rerun[k].first, metrics[k].first);
        const bool both_nan = std::isnan(rerun[k].second) && std::isnan(metrics[k].second);
        EXPECT_TRUE(both_nan || rerun[k].second == metrics[k].second)
            << "cell " << c << " " << rerun[k].first;
      }
      // The switch rate matters: without it (β* alone) the same trial scores otherwise.
      const Scenario beta_only = load_scenario(plan.spec.directory / plan.trials[c].scenario,
                                               plan.scenario_overrides(c, fit.beta_star));
      const auto other = Simulation(beta_only).run(plan.trials[c].seed).metric_list();
      for (std::size_t k = 0; k < other.size() && k < metrics.size(); ++k) {
        if (other[k].first == "rbii-2.log_loss") {
          changed += other[k].second != metrics[k].second ? 1 : 0;
        }
      }
    }
    for (const std::size_t c : plan.training_trials[si]) {
      for (const auto& o : plan.cell(c, fit.beta_star, fit.parameters)) {
        EXPECT_NE(o.path.rfind("inference.", 0), 0u) << o.path;
      }
    }
  }
  EXPECT_EQ(rates.size(), 2u) << "two subjects, two fitted switch rates";
  EXPECT_GT(changed, 0);
  // A resume with a stored fitted value that this run does not reproduce is refused.
  const std::string sql =
      "UPDATE subject_fit SET value = value + 0.25 WHERE subject = '" + plan.subjects[1].id + "'";
  ASSERT_EQ(sqlite3_exec(db.connection(), sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  EXPECT_THAT(error_of([&] { (void)run_study(plan, db, quiet(2)); }),
              HasSubstr("subject " + plan.subjects[1].id + ": the stored fit"));
}

}  // namespace
}  // namespace telos::scenarios
