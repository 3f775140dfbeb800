#include "telos/scenarios/inference_section.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "support/input_error_text.hpp"
#include "telos/models/inference/transition.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;

using telos::test::error_of;

TEST(InferenceSection, ReadsGoalsWithQuaternionOrRpy) {
  const auto root = YamlNode::load_string(
      "goals:\n"
      "  - {name: cup, position: [0.4, -0.2, 0.1], orientation: [0, 0, 1, 0]}\n"
      "  - {name: jar, position: [0.5, 0.0, 0.1], rpy: [0, 0, 1.5707963267948966]}\n"
      "  - {name: box, position: [0.3, 0.1, 0.05]}\n",
      "g.yaml");
  const auto goals = read_goals(root.at("goals"));
  ASSERT_EQ(goals.size(), 3u);
  EXPECT_EQ(goals[0].name, "cup");
  EXPECT_EQ(goals[0].pose.position, Vec3(0.4, -0.2, 0.1));
  // [0, 0, 1, 0] is a half turn about y: x maps to -x.
  EXPECT_NEAR((goals[0].pose.rotation() * Vec3::UnitX() - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
  // yaw = π/2 turns x onto y.
  EXPECT_NEAR((goals[1].pose.rotation() * Vec3::UnitX() - Vec3(0, 1, 0)).norm(), 0.0, 1e-12);
  EXPECT_TRUE(goals[2].pose.orientation.isApprox(Quat::Identity()));
}

TEST(InferenceSection, GoalErrorsPointAtTheEntry) {
  const auto root = YamlNode::load_string(
      "goals:\n"
      "  - {name: cup, position: [0.4, -0.2, 0.1]}\n"
      "  - {name: cup, position: [0.5, 0.0, 0.1]}\n",
      "dup.yaml");
  EXPECT_THAT(error_of([&] { (void)read_goals(root.at("goals")); }),
              HasSubstr("dup.yaml:3:12: goals[1].name: duplicate goal name 'cup'"));
  const auto bad = YamlNode::load_string(
      "goals:\n  - {name: a, position: [0, 0, 0], orientation: [1, 1, 0, 0]}\n"
      "  - {name: b, position: [0, 0], colour: red}\n",
      "bad.yaml");
  EXPECT_THAT(error_of([&] { (void)read_goal(bad.at("goals").at(0)); }),
              HasSubstr("goals[0].orientation: expected a unit quaternion"));
  EXPECT_THAT(error_of([&] { (void)read_goal(bad.at("goals").at(1)); }),
              HasSubstr("goals[1].colour: unknown key"));
  EXPECT_THAT(error_of([&] {
                (void)read_goals(YamlNode::load_string("goals: []\n", "e.yaml").at("goals"));
              }),
              HasSubstr("goals: expected at least one goal"));
}

TEST(InferenceSection, ReadsAndChecksInferenceParameters) {
  const auto root = YamlNode::load_string(
      "inference:\n  delta: 0.05\n  beta: 3\n  subspace: full\n  prior: [1, 3]\n", "i.yaml");
  const auto config = read_inference(root.at("inference"), 2);
  EXPECT_EQ(config.delta, 0.05);
  EXPECT_EQ(config.beta, 3.0);
  EXPECT_EQ(config.subspace, models::ActionSubspace::kFull);
  EXPECT_EQ(config.prior, (std::vector<double>{1, 3}));
  EXPECT_EQ(config.kappa, 2.0);  // untouched: the default of docs/model.md

  // With 3 goals Δ may be at most (n-1)/n = 2/3; 0.7 is out of range, reported at its line.
  const auto bad = YamlNode::load_string("inference:\n  delta: 0.7\n", "b.yaml");
  EXPECT_THAT(error_of([&] { (void)read_inference(bad.at("inference"), 3); }),
              HasSubstr("b.yaml:2:10: inference.delta: "));
  const auto unknown = YamlNode::load_string("inference:\n  betta: 1\n", "u.yaml");
  EXPECT_THAT(error_of([&] { (void)read_inference(unknown.at("inference"), 3); }),
              HasSubstr("u.yaml:2:10: inference.betta: unknown key"));
}

std::string inference_error(const std::string& yaml, const std::vector<Override>& o = {}) {
  try {
    (void)read_inference(YamlNode::load_string(yaml, "f.yaml", o).at("inference"), 2);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(InferenceSection, GivesEitherDeltaOrTheSwitchRate) {
  const std::string both = "inference:\n  delta: 0.1\n  switch_rate_hz: 0.5\n";
  EXPECT_EQ(inference_error(both),
            "f.yaml:3:19: inference.switch_rate_hz: expected either delta (per inference step) "
            "or switch_rate_hz (per second), not both");
  const auto rate = read_inference(
      YamlNode::load_string("inference: {switch_rate_hz: 0.25}\n", "f.yaml").at("inference"), 2);
  EXPECT_EQ(rate.switch_rate_hz, 0.25);
  EXPECT_EQ(rate.step_delta(2, 0.1), models::switch_delta(0.25, 0.1, 2));
  // An override (a --set, a sweep's grid) of one parametrisation replaces the file's other one.
  const auto swept = read_inference(YamlNode::load_string("inference: {delta: 0.1}\n", "f.yaml",
                                                          {{"inference.switch_rate_hz", "0.5"}})
                                        .at("inference"),
                                    2);
  EXPECT_EQ(swept.switch_rate_hz, 0.5);
  const auto back = read_inference(YamlNode::load_string("inference: {switch_rate_hz: 0.5}\n",
                                                         "f.yaml", {{"inference.delta", "0.2"}})
                                       .at("inference"),
                                   2);
  EXPECT_FALSE(back.switch_rate_hz.has_value());
  EXPECT_EQ(back.delta, 0.2);
  EXPECT_EQ(back.step_delta(2, 5.0), 0.2);
  EXPECT_EQ(inference_error("inference: {switch_rate_hz: -1}\n"),
            "f.yaml:1:29: inference.switch_rate_hz: expected a finite rate >= 0 (Hz), got -1");
}

}  // namespace
}  // namespace telos::scenarios
