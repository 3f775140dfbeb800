#include "telos/scenarios/scenario_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "support/input_error_text.hpp"
#include "support/source_tree.hpp"

namespace telos::scenarios {
namespace {

using telos::test::error_of;
using telos::test::paper_scenario;

// Flow and block maps, lists of maps, a key with no value and comments: what an override may
// reach through. Line numbers matter to the messages below.
constexpr const char* kFileText =
    "# a scenario with every kind of node an override meets\n"          // line 1
    "trial: {dt: 0.01, time_limit_s: 20, seed: 3}\n"                    // 2
    "world:\n"                                                          // 3
    "  table: {size: [1.2, 1.6, 0.05], position: [0.35, 0, -0.025]}\n"  // 4
    "  objects:\n"                                                      // 5
    "    - {name: a, shape: cylinder, radius: 0.03, height: 0.1, position: [0.45, -0.1, 0.05]}\n"
    "    - name: b\n"                                            // 7
    "      shape: box\n"                                         // 8
    "      size: [0.05, 0.05, 0.1]\n"                            // 9
    "      position: [0.45, -0.35, 0.05]\n"                      // 10
    "goals:\n"                                                   // 11
    "  - {name: a, object: a, position: [0.45, -0.1, 0.06]}\n"   // 12
    "  - {name: b, object: b, position: [0.45, -0.35, 0.06]}\n"  // 13
    "robot:\n"                                                   // 14
    "  start: home\n"                                            // 15
    "interface: {type: joystick, max_linear: 0.15}\n"            // 16
    "operator:\n"                                                // 17
    "  profile: novice\n"                                        // 18
    "  params: {beta_true: 3}\n"                                 // 19
    "inference:\n"                                               // 20
    "  delta: 0.2\n"                                             // 21
    "assistance: {estimator: none}\n";                           // 22

std::filesystem::path write_scenario_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "telos_scenario_file_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

// Overrides good and bad, on existing keys and new ones, on maps, lists and scalars.
const std::vector<Override>& file_override_pool() {
  static const std::vector<Override> pool = {
      {"inference.beta", "4"},
      {"inference.delta", "0.05"},
      {"inference.kappa", "3"},
      {"inference.bogus", "1"},
      {"inference", "{delta: 0.3}"},
      {"assistance.estimator", "rbii-2"},
      {"assistance.estimator", "nobody"},
      {"assistance.max_linear", "0.1"},
      {"operator.goal", "b"},
      {"operator.goal", "c"},
      {"operator.params.beta_true", "6"},
      {"operator.params.reaction_delay_s", "90"},
      {"operator.intent.change_probability", "1"},
      {"operator.intent.change_window", "[0.3, 0.5]"},
      {"operator.model", "correlated"},
      {"operator.profile", "end-user"},
      {"trial.seed", "17"},
      {"trial.dt", "abc"},
      {"trial.dt.x", "1"},
      {"trial.time_limit_s", "5"},
      {"robot.start", "[4.8, 2.9, 1.0, 4.2, 1.4, 1.3]"},
      {"robot.start[2]", "1.1"},
      {"robot.gripper", "0.5"},
      {"world.objects[1].size", "[0.06, 0.06, 0.1]"},
      {"world.objects[0].radius", "-1"},
      {"world.objects[3].radius", "0.02"},
      {"world.table.position[2]", "-0.03"},
      {"goals[0].position", "[0.45, -0.12, 0.06]"},
      {"goals[1].name", "a"},
      {"goals[0].orientation", "[1, 0, 0, 0]"},
      {"interface.dead_zone", "0.1"},
      {"interface.dead_zone", "2"},
      {"interface.type", "sip-n-puff"},
      {"planner.seed", "9"},
      {"planner.name", "straight-line"},
      {"planner.max_iterations", "0"},
      {"description", "another"},
      {"name", "renamed"},
      {"extra.key", "1"},
      {"a..b", "1"},
      {"goals[x]", "1"},
      {"inference.beta", "[unclosed"},
  };
  return pool;
}

// The first field in which two scenarios differ ("" when none does): every field of a Scenario
// that has a value to compare, and the content hash.
std::string scenario_difference(const Scenario& a, const Scenario& b) {
  const auto draw = [](const Scenario& s) -> std::optional<models::IntentDrawOptions> {
    if (const auto* d = std::get_if<models::IntentDrawOptions>(&s.intent)) return *d;
    return std::nullopt;
  };
  const auto locations = [](const Scenario& s) {
    std::vector<std::string> out;
    for (const auto& l : s.goal_locations) out.push_back(format_location(l));
    return out;
  };
  // Every field of OperatorParams is a double (no padding): equal bytes are equal values.
  static_assert(sizeof(models::OperatorParams) % sizeof(double) == 0);
  const std::vector<std::pair<const char*, bool>> same = {
      {"name", a.name == b.name},
      {"description", a.description == b.description},
      {"source", a.source == b.source},
      {"content_hash", a.content_hash == b.content_hash},
      {"trial", a.trial.dt_s == b.trial.dt_s && a.trial.time_limit_s == b.trial.time_limit_s &&
                    a.trial.seed == b.trial.seed},
      {"scene", a.scene.content_hash() == b.scene.content_hash()},
      {"goal_locations", locations(a) == locations(b)},
      {"start", a.start == b.start && a.start_gripper == b.start_gripper},
      {"interface", a.interface == b.interface},
      {"speeds", a.speeds.max_linear == b.speeds.max_linear &&
                     a.speeds.max_angular == b.speeds.max_angular &&
                     a.speeds.max_gripper == b.speeds.max_gripper},
      {"thresholds", a.thresholds.dead_zone == b.thresholds.dead_zone &&
                         a.thresholds.soft_threshold == b.thresholds.soft_threshold &&
                         a.thresholds.dead_band_threshold == b.thresholds.dead_band_threshold &&
                         a.thresholds.hard_threshold == b.thresholds.hard_threshold},
      {"operator_params",
       std::memcmp(&a.operator_params, &b.operator_params, sizeof(models::OperatorParams)) == 0},
      {"operator", a.operator_profile == b.operator_profile &&
                       a.operator_model == b.operator_model && a.operator_log == b.operator_log},
      {"intent", a.intent.index() == b.intent.index() &&
                     (!draw(a) || (draw(a)->initial_goal == draw(b)->initial_goal &&
                                   draw(a)->change_probability == draw(b)->change_probability &&
                                   draw(a)->nominal_duration_s == draw(b)->nominal_duration_s &&
                                   draw(a)->change_window_begin == draw(b)->change_window_begin &&
                                   draw(a)->change_window_end == draw(b)->change_window_end))},
      {"inference", a.inference == b.inference},
      {"assistance", a.assistance.estimator == b.assistance.estimator &&
                         a.assistance.max_linear == b.assistance.max_linear},
      {"planner", a.planner.name == b.planner.name &&
                      a.planner.max_iterations == b.planner.max_iterations &&
                      a.planner.approach_offset_m == b.planner.approach_offset_m &&
                      a.planner.seed == b.planner.seed},
  };
  for (const auto& [field, equal] : same) {
    if (!equal) return field;
  }
  return "";
}

// `file.scenario(o)` against `load_scenario(path, o)`: the same scenario, or the same message.
void expect_as_load_scenario(const ScenarioFile& file, const std::vector<Override>& o) {
  std::optional<Scenario> loaded;
  const std::string loaded_error = error_of([&] { loaded = load_scenario(file.path(), o); });
  std::optional<Scenario> made;
  const std::string made_error = error_of([&] { made = file.scenario(o); });
  EXPECT_EQ(made_error, loaded_error);
  ASSERT_EQ(made.has_value(), loaded.has_value());
  if (made) {
    EXPECT_EQ(scenario_difference(*made, *loaded), "");
  }
}

TEST(ScenarioFile, WithoutOverridesIsTheLoadedScenario) {
  for (const char* name : {"task2-joystick.yaml", "training-sip-n-puff.yaml"}) {
    const ScenarioFile file(paper_scenario(name));
    EXPECT_TRUE(file.copies_parsed_file()) << name;  // not parsed again per scenario
    expect_as_load_scenario(file, {});
  }
  const ScenarioFile plain(write_scenario_file("plain.yaml", kFileText));
  EXPECT_TRUE(plain.copies_parsed_file());
  expect_as_load_scenario(plain, {});
}

RC_GTEST_PROP(ScenarioFile, EqualsLoadScenarioForAnyOverrides, ()) {
  static const ScenarioFile file(write_scenario_file("any.yaml", kFileText));
  const auto& pool = file_override_pool();
  const auto picks = *rc::gen::container<std::vector<std::size_t>>(
      *rc::gen::inRange<std::size_t>(0, 6), rc::gen::inRange<std::size_t>(0, pool.size()));
  std::vector<Override> overrides;
  for (const auto i : picks) overrides.push_back(pool[i]);
  std::optional<Scenario> loaded;
  const std::string loaded_error =
      error_of([&] { loaded = load_scenario(file.path(), overrides); });
  std::optional<Scenario> made;
  const std::string made_error = error_of([&] { made = file.scenario(overrides); });
  RC_ASSERT(made_error == loaded_error);
  RC_ASSERT(made.has_value() == loaded.has_value());
  if (made) {
    RC_ASSERT(scenario_difference(*made, *loaded) == "");
  }
}

TEST(ScenarioFile, EveryFieldAgreesUnderEachOverride) {
  const ScenarioFile file(write_scenario_file("each.yaml", kFileText));
  for (const auto& o : file_override_pool()) {
    SCOPED_TRACE(o.path + "=" + o.value);
    expect_as_load_scenario(file, {o});
  }
}

TEST(ScenarioFile, ABadOverrideGivesTheSameOneLineMessage) {
  const ScenarioFile file(write_scenario_file("bad.yaml", kFileText));
  const std::string path = file.path().string();
  // At the file's line when the override leaves the key's own node alone.
  EXPECT_EQ(error_of([&] {
              (void)file.scenario({{"trial.dt.x", "1"}});
            }),
            error_of([&] {
              (void)load_scenario(path, {{"trial.dt.x", "1"}});
            }));
  const std::string unknown = error_of([&] { (void)file.scenario({{"operator.goal", "c"}}); });
  EXPECT_EQ(unknown, "--set operator.goal: no goal called 'c'; expected one of: a, b");
  const std::string in_file = error_of([&] {
    (void)file.scenario({{"operator.params.reaction_delay_s", "90"}});
  });
  EXPECT_EQ(in_file, error_of([&] {
              (void)load_scenario(path, {{"operator.params.reaction_delay_s", "90"}});
            }));
  // A message located in the file: the node's line and column as the file has them.
  const std::string dup = error_of([&] { (void)file.scenario({{"goals[1].name", "a"}}); });
  EXPECT_EQ(dup, error_of([&] { (void)load_scenario(path, {{"goals[1].name", "a"}}); }));
  const std::string unknown_key = error_of([&] { (void)file.scenario({{"extra.key", "1"}}); });
  EXPECT_EQ(unknown_key, error_of([&] { (void)load_scenario(path, {{"extra.key", "1"}}); }));
  EXPECT_EQ(unknown_key.find('\n'), std::string::npos);
}

TEST(ScenarioFile, MessagesNameTheLineAndColumnOfTheFile) {
  // An override elsewhere in the document must leave the file's locations as they are.
  const ScenarioFile file(
      write_scenario_file("lines.yaml", std::string(kFileText) + "planner: {bad: 1}\n"));
  const std::string e = error_of([&] { (void)file.scenario({{"inference.beta", "2"}}); });
  EXPECT_THAT(e, ::testing::HasSubstr("lines.yaml:23:11: planner.bad: unknown key"));
  EXPECT_EQ(e, error_of([&] { (void)load_scenario(file.path(), {{"inference.beta", "2"}}); }));
}

TEST(ScenarioFile, MakingScenariosLeavesTheFileAsParsed) {
  const ScenarioFile file(write_scenario_file("untouched.yaml", kFileText));
  const std::string before = file.scenario().content_hash;
  (void)file.scenario({{"inference.beta", "7"}, {"goals[0].position", "[0.45, -0.12, 0.06]"}});
  (void)error_of([&] { (void)file.scenario({{"operator.params.beta_true", "oops"}}); });
  EXPECT_EQ(file.scenario().content_hash, before);
  EXPECT_EQ(file.scenario().inference.beta, load_scenario(file.path()).inference.beta);
}

TEST(ScenarioFile, AnAliasedFileIsParsedAgainAndStillAgrees) {
  // An override through an alias changes both places in a fresh parse; a copy of the tree would
  // change one, so such a file is parsed again for every scenario.
  std::string text = kFileText;
  text += "planner: &p {seed: 4}\n";
  const ScenarioFile file(write_scenario_file("alias.yaml", text + "description: *p\n"));
  EXPECT_FALSE(file.copies_parsed_file());
  expect_as_load_scenario(file, {{"planner.seed", "5"}});
  expect_as_load_scenario(file, {});
}

TEST(ScenarioFile, ThreadsMakeTheSameScenariosAtOnce) {
  const ScenarioFile file(paper_scenario("task2-joystick.yaml"));
  const std::vector<Override> o = {{"inference.beta", "3.5"}, {"operator.goal", "cup_right"}};
  const std::string expected = load_scenario(file.path(), o).content_hash;
  std::vector<std::string> hashes(4);
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < hashes.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 20; ++k) hashes[t] = file.scenario(o).content_hash;
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& h : hashes) EXPECT_EQ(h, expected);
}

TEST(ScenarioFile, AFileThatDoesNotLoadFailsAsLoadScenarioDoes) {
  const auto missing = std::filesystem::temp_directory_path() / "telos_no_such_scenario.yaml";
  EXPECT_EQ(error_of([&] { (void)ScenarioFile(missing); }),
            error_of([&] { (void)load_scenario(missing); }));
  const auto broken = write_scenario_file("broken.yaml", "trial: {dt: [\n");
  EXPECT_EQ(error_of([&] { (void)ScenarioFile(broken); }),
            error_of([&] { (void)load_scenario(broken); }));
  EXPECT_NE(error_of([&] { (void)ScenarioFile(broken); }), "");
}

}  // namespace
}  // namespace telos::scenarios
