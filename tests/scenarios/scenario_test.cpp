#include "telos/scenarios/scenario.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "support/input_error_text.hpp"
#include "support/source_tree.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;

using telos::test::paper_scenario;
using telos::test::source_dir;

using telos::test::error_of;

// A small valid scenario; each bad-input test breaks one line of it.
constexpr const char* kBase =
    "trial: {dt: 0.01, time_limit_s: 20, seed: 3}\n"                    // line 1
    "world:\n"                                                          // 2
    "  table: {size: [1.2, 1.6, 0.05], position: [0.35, 0, -0.025]}\n"  // 3
    "  objects:\n"                                                      // 4
    "    - {name: a, shape: cylinder, radius: 0.03, height: 0.1, position: [0.45, -0.1, 0.05]}\n"
    "    - {name: b, shape: box, size: [0.05, 0.05, 0.1], position: [0.45, -0.35, 0.05]}\n"
    "goals:\n"                                                   // 7
    "  - {name: a, object: a, position: [0.45, -0.1, 0.06]}\n"   // 8
    "  - {name: b, object: b, position: [0.45, -0.35, 0.06]}\n"  // 9
    "interface: {type: joystick}\n"                              // 10
    "inference: {delta: 0.2}\n";                                 // 11

Scenario read(const std::string& text, const std::vector<Override>& overrides = {}) {
  return read_scenario(YamlNode::load_string(text, "s.yaml", overrides));
}

TEST(Scenario, ReadsEverySection) {
  const Scenario s = read(kBase);
  EXPECT_EQ(s.name, "s");
  EXPECT_EQ(s.trial.time_limit_s, 20.0);
  EXPECT_EQ(s.trial.seed, 3u);
  ASSERT_EQ(s.scene.goals().size(), 2u);
  EXPECT_EQ(s.scene.objects().size(), 2u);
  EXPECT_EQ(s.scene.goals()[1].object, "b");
  EXPECT_EQ(s.inference.delta, 0.2);
  EXPECT_EQ(s.interface, models::InterfaceKind::kJoystick);
  EXPECT_FALSE(s.assistance.estimator.has_value());
  EXPECT_EQ(s.start, kinova_home());
  EXPECT_EQ(s.content_hash.size(), 16u);
}

TEST(Scenario, OverridesChangeValuesAndTheHash) {
  const Scenario a = read(kBase);
  const Scenario b = read(
      kBase, {parse_override("assistance.estimator=rbii-2"), parse_override("inference.beta=4")});
  EXPECT_EQ(b.assistance.estimator, models::EstimatorKind::kRbii2);
  EXPECT_EQ(b.inference.beta, 4.0);
  EXPECT_NE(a.content_hash, b.content_hash);
  EXPECT_EQ(a.content_hash, read(kBase).content_hash);
  // The autonomy command's own speed limit: absent by default (the interface's is used).
  EXPECT_FALSE(a.assistance.max_linear.has_value());
  EXPECT_EQ(read(kBase, {parse_override("assistance.max_linear=0.07")}).assistance.max_linear,
            0.07);
  EXPECT_THAT(error_of([&] { (void)read(kBase, {parse_override("assistance.max_linear=0")}); }),
              HasSubstr("--set assistance.max_linear: expected a positive number"));
}

TEST(Scenario, BadInputNamesFileLineColumnAndKey) {
  const std::string base = kBase;
  const auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = base;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  // An unknown key (a typo).
  EXPECT_EQ(error_of([&] { (void)read(replace("seed: 3", "sede: 3")); }),
            "s.yaml:1:37: trial.sede: unknown key; expected one of: dt, time_limit_s, seed");
  // A wrong type.
  EXPECT_THAT(error_of([&] { (void)read(replace("time_limit_s: 20", "time_limit_s: soon")); }),
              HasSubstr("s.yaml:1:33: trial.time_limit_s: expected a number, got 'soon'"));
  // A missing required key.
  EXPECT_THAT(error_of([&] { (void)read(replace("interface: {type: joystick}\n", "")); }),
              HasSubstr("(top level): missing required key 'interface'"));
  // dt <= 0.
  EXPECT_THAT(error_of([&] { (void)read(replace("dt: 0.01", "dt: 0")); }),
              HasSubstr("s.yaml:1:13: trial.dt: expected a positive number"));
  // Δ outside [0, (n-1)/n] = [0, 0.5] for two goals.
  EXPECT_THAT(error_of([&] { (void)read(replace("delta: 0.2", "delta: 0.6")); }),
              HasSubstr("s.yaml:11:20: inference.delta"));
  // Duplicate goal names.
  EXPECT_THAT(error_of([&] { (void)read(replace("{name: b, object: b", "{name: a, object: b")); }),
              HasSubstr("duplicate goal name 'a'"));
  // A goal out of reach: 1.5 m away.
  EXPECT_THAT(
      error_of([&] {
        (void)read(replace("position: [0.45, -0.35, 0.06]", "position: [1.5, -0.35, 0.06]"));
      }),
      HasSubstr("s.yaml:9:36: goals[1].position: the goal is"));
  // An unknown interface.
  EXPECT_THAT(error_of([&] { (void)read(replace("type: joystick", "type: mouse")); }),
              HasSubstr("interface.type: expected one of: joystick, sip-n-puff; got 'mouse'"));
  // A goal attached to an object that does not exist.
  EXPECT_THAT(error_of([&] { (void)read(replace("object: b,", "object: c,")); }),
              HasSubstr("goals[1].object: no object called 'c'"));
  // A bad override names itself.
  EXPECT_THAT(error_of([&] { (void)read(kBase, {parse_override("trial.dt=-1")}); }),
              HasSubstr("--set trial.dt: expected a positive number"));
}

// Every size-driving value is bounded where it is read (docs/scenario.md's table), at its key.
TEST(Scenario, SizeDrivingValuesAreBoundedAtTheirKeys) {
  const auto error_for = [](const std::string& o) {
    return error_of([&] { (void)read(kBase, {parse_override(o)}); });
  };
  EXPECT_EQ(error_for("trial.time_limit_s=1e8"),
            "--set trial.time_limit_s: expected at most 1000000 ticks per trial "
            "(time_limit_s / dt), got 10000000000");
  EXPECT_EQ(error_for("trial.time_limit_s=10000"), "");  // exactly 1e6 ticks
  EXPECT_EQ(error_for("inference.rate_hz=100.5"),
            "--set inference.rate_hz: expected at most one inference step per tick, 1 / dt = 100 "
            "Hz, got 100.5");
  EXPECT_EQ(error_for("inference.window_s=1e18"),
            "--set inference.window_s: expected at most 10000 samples in the moving-average window "
            "(window_s * rate_hz), got 1e+19");
  EXPECT_EQ(error_for("operator.params.reaction_delay_s=1e17"),
            "--set operator.params.reaction_delay_s: expected a reaction delay of at most 127 "
            "ticks (1.27 s at dt 0.01 s), got 1e+17 s");
  EXPECT_EQ(error_for("operator.params.reaction_delay_s=1.27"), "");
  EXPECT_EQ(error_for("world.objects[0].radius=1e11"),
            "--set world.objects[0].radius: expected a radius of at most 10 m");
  EXPECT_EQ(error_for("planner.max_iterations=10000001"),
            "--set planner.max_iterations: expected a number of iterations in [1, 10000000], got "
            "10000001");
}

// One name rule for the scenario, its objects and goals; names are unique per kind.
TEST(Scenario, NamesFollowTheNameRuleAndAreUnique) {
  EXPECT_THAT(error_of([] { (void)read(kBase, {parse_override("name=../../escaped")}); }),
              HasSubstr("--set name: expected a name of 1 to 64 characters"));
  EXPECT_THAT(error_of([] { (void)read(kBase, {parse_override("goals[0].name=\"a,b\"")}); }),
              HasSubstr("--set goals[0].name: expected a name"));
  EXPECT_EQ(error_of([] { (void)read(kBase, {parse_override("world.objects[1].name=a")}); }),
            "--set world.objects[1].name: duplicate object name 'a' (also world.objects[0])");
  // Without a name, the file's stem is the name, and must follow the rule too.
  EXPECT_THAT(error_of([] { (void)read_scenario(YamlNode::load_string(kBase, "a b.yaml")); }),
              HasSubstr("the file's stem is no scenario name"));
}

TEST(Scenario, InterfaceThresholdsAreKeysOfTheirOwnDevice) {
  // Defaults: a dead zone of 0.05; Sip-N-Puff thresholds 0.002 / 0.3 / 0.5.
  const Scenario d = read(kBase);
  EXPECT_EQ(d.thresholds.dead_zone, 0.05);
  EXPECT_EQ(d.thresholds.soft_threshold, 0.002);
  EXPECT_EQ(d.thresholds.dead_band_threshold, 0.3);
  EXPECT_EQ(d.thresholds.hard_threshold, 0.5);
  EXPECT_EQ(read(kBase, {parse_override("interface.dead_zone=0.1")}).thresholds.dead_zone, 0.1);
  const Scenario sip = read(kBase, {parse_override("interface={type: sip-n-puff, "
                                                   "soft_threshold: 0.01, hard_threshold: 0.7}")});
  EXPECT_EQ(sip.thresholds.soft_threshold, 0.01);
  EXPECT_EQ(sip.thresholds.dead_band_threshold, 0.3);
  EXPECT_EQ(sip.thresholds.hard_threshold, 0.7);
  // Out of range, out of order, or for the other device: the key and what was expected.
  EXPECT_EQ(error_of([&] { (void)read(kBase, {parse_override("interface.dead_zone=1")}); }),
            "--set interface.dead_zone: expected a dead zone in [0, 1), got 1");
  EXPECT_EQ(error_of([&] { (void)read(kBase, {parse_override("interface.hard_threshold=0.4")}); }),
            "--set interface.hard_threshold: a pressure threshold of the sip-n-puff, not of the "
            "joystick");
  EXPECT_EQ(error_of([&] {
              (void)read(kBase, {parse_override("interface={type: sip-n-puff, dead_zone: 0.1}")});
            }),
            "--set interface: interface.dead_zone: the dead zone of the joystick, not of the "
            "sip-n-puff");
  EXPECT_EQ(error_of([&] {
              (void)read(kBase,
                         {parse_override("interface={type: sip-n-puff, hard_threshold: 0.25}")});
            }),
            "--set interface: interface.hard_threshold: expected 0 < soft_threshold < "
            "dead_band_threshold < hard_threshold < 1, got 0.002, 0.3, 0.25");
}

TEST(Scenario, AStudyFileIsRefusedAsOne) {
  EXPECT_EQ(error_of([] {
              (void)read_scenario(YamlNode::load_string("groups: []\ntasks: []\n", "st.yaml"));
            }),
            "st.yaml: this is a study file (it has 'groups' and 'tasks'), not a scenario: run it "
            "with telos study (docs/study.md)");
}

TEST(Scenario, AnUnknownGoalListsTheGoals) {
  EXPECT_EQ(error_of([&] { (void)read(kBase, {parse_override("operator.goal=c")}); }),
            "--set operator.goal: no goal called 'c'; expected one of: a, b");
}

TEST(Scenario, StartOutOfLimitsOrInCollisionIsRejected) {
  std::string text = kBase;
  // j2 = 0.1 rad is below its 50° limit.
  EXPECT_THAT(
      error_of([&] { (void)read(text + "robot: {start: [4.8, 0.1, 1.0, 4.2, 1.4, 1.3]}\n"); }),
      HasSubstr("robot.start: joint 2 at"));
  // A box around the home pose's hand puts the start in collision.
  const std::string colliding =
      "trial: {dt: 0.01}\n"
      "world:\n"
      "  objects:\n"
      "    - {name: wall, shape: box, size: [0.3, 0.3, 0.3], position: [0.2149, -0.2036, 0.4187]}\n"
      "goals:\n  - {name: g, position: [0.45, -0.1, 0.1]}\n"
      "interface: {type: joystick}\n";
  EXPECT_THAT(error_of([&] { (void)read(colliding); }),
              HasSubstr("the start configuration is in collision"));
}

TEST(Scenario, EveryPaperScenarioLoads) {
  int n = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(source_dir() / "scenarios" / "paper")) {
    if (entry.path().extension() != ".yaml") continue;
    if (entry.path().stem() == "study") continue;  // the study file (docs/study.md)
    EXPECT_NO_THROW((void)load_scenario(entry.path())) << entry.path();
    ++n;
  }
  EXPECT_EQ(n, 26);  // 4 tasks and 8 scenes of the paper, and the study's training task, x 2
  const Scenario s = load_scenario(paper_scenario("task3-sip-n-puff.yaml"));
  EXPECT_EQ(s.scene.goals().size(), 4u);
  EXPECT_EQ(s.interface, models::InterfaceKind::kSipNPuff);
  // Task 3's outer goals are task 2's outer grasp poses.
  const Scenario t2 = load_scenario(paper_scenario("task2-joystick.yaml"));
  EXPECT_EQ(s.scene.goals()[0].goal.pose.position, t2.scene.goals()[0].goal.pose.position);
  EXPECT_EQ(s.scene.goals()[3].goal.pose.position, t2.scene.goals()[2].goal.pose.position);
}

}  // namespace
}  // namespace telos::scenarios
