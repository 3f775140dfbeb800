#include "telos/scenarios/yaml_node.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error_text.hpp"

namespace telos::scenarios {
namespace {

using ::testing::HasSubstr;

// Runs `f` and returns the InputError's message ("" when nothing was thrown).
using telos::test::error_of;

constexpr const char* kDoc =
    "trial:\n"
    "  dt: 0.01\n"
    "  seed: 7\n"
    "world:\n"
    "  objects:\n"
    "    - name: cup\n"
    "      size: [0.1, 0.2, 0.3]\n"
    "    - name: bowl\n"
    "      size: [0.1, abc, 0.3]\n";

TEST(YamlNode, ReadsTypedValues) {
  const auto root = YamlNode::load_string(kDoc, "s.yaml");
  EXPECT_EQ(root.at("trial").at("dt").as_double(), 0.01);
  EXPECT_EQ(root.at("trial").at("seed").as_uint(), 7u);
  EXPECT_EQ(root.at("world").at("objects").size(), 2u);
  EXPECT_EQ(root.at("world").at("objects").at(0).at("size").as_vec3(), Vec3(0.1, 0.2, 0.3));
}

TEST(YamlNode, ErrorsNameFileLineColumnAndKeyPath) {
  const auto root = YamlNode::load_string(kDoc, "s.yaml");
  // "abc" stands on line 9, column 19 (1-based: six spaces, "size: [0.1, " then "abc").
  EXPECT_EQ(error_of([&] { (void)root.at("world").at("objects").at(1).at("size").as_vec3(); }),
            "s.yaml:9:19: world.objects[1].size[1]: expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { (void)root.at("trial").at("limit"); }),
            "s.yaml:2:3: trial: missing required key 'limit'");
  EXPECT_EQ(error_of([&] { root.at("trial").expect_keys({"dt"}); }),
            "s.yaml:3:3: trial.seed: unknown key; expected one of: dt");
  EXPECT_EQ(error_of([&] {
              (void)root.at("trial").at("dt").as_choice({"a", "b"});
            }),
            "s.yaml:2:7: trial.dt: expected one of: a, b; got '0.01'");
}

TEST(YamlNode, RangeChecks) {
  const auto root = YamlNode::load_string("a: -1\nb: .inf\nc: yes\n", "r.yaml");
  EXPECT_THAT(error_of([&] { (void)root.at("a").as_positive(); }),
              HasSubstr("r.yaml:1:4: a: expected a positive number, got -1"));
  EXPECT_THAT(error_of([&] { (void)root.at("b").as_double(); }),
              HasSubstr("b: expected a finite number"));
  EXPECT_THAT(error_of([&] { (void)root.at("c").as_bool(); }),
              HasSubstr("c: expected true or false, got 'yes'"));
  EXPECT_THAT(error_of([&] { (void)root.at("a").as_uint(); }),
              HasSubstr("a: expected a non-negative integer"));
}

TEST(YamlNode, ParseErrorsAndEmptyFiles) {
  EXPECT_THAT(error_of([] { (void)YamlNode::load_string("a: [1, 2\n", "bad.yaml"); }),
              HasSubstr("bad.yaml:"));
  EXPECT_EQ(error_of([] { (void)YamlNode::load_string("", "empty.yaml"); }),
            "empty.yaml: the file is empty");
  EXPECT_THAT(error_of([] { (void)YamlNode::load_file("/nonexistent/x.yaml"); }),
              HasSubstr("/nonexistent/x.yaml: cannot open"));
}

TEST(YamlNode, OverridesReplaceValuesAndNameThemselvesInErrors) {
  const auto root = YamlNode::load_string(
      kDoc, "s.yaml",
      {parse_override("trial.dt=0.02"), parse_override("world.objects[1].size=[1,2,3]"),
       parse_override("trial.seed=-4")});
  EXPECT_EQ(root.at("trial").at("dt").as_double(), 0.02);
  EXPECT_EQ(root.at("world").at("objects").at(1).at("size").as_vec3(), Vec3(1, 2, 3));
  EXPECT_EQ(error_of([&] { (void)root.at("trial").at("seed").as_uint(); }),
            "--set trial.seed: expected a non-negative integer, got '-4'");
  EXPECT_THAT(error_of([] { (void)parse_override("novalue"); }),
              HasSubstr("expected key.path=value"));
  EXPECT_THAT(error_of([] {
                (void)YamlNode::load_string(kDoc, "s.yaml",
                                            {parse_override("world.objects[5].x=1")});
              }),
              HasSubstr("past the end"));
}

// yaml-cpp keeps the first of two equal keys silently; the loader names the second.
TEST(YamlNode, DuplicateKeysAreAnErrorAtTheSecond) {
  EXPECT_EQ(error_of([] {
              (void)YamlNode::load_string("trial:\n  dt: 0.01\n  seed: 1\n  dt: 5\n", "d.yaml");
            }),
            "d.yaml:4:3: trial.dt: duplicate key; it is first given at line 2");
  // In a map inside a list, and in a flow map.
  EXPECT_EQ(
      error_of([] { (void)YamlNode::load_string("goals:\n  - {name: a, name: b}\n", "f.yaml"); }),
      "f.yaml:2:15: goals[0].name: duplicate key; it is first given at line 2");
  // The same key in two different maps is no duplicate, nor is a map reached twice by an alias.
  EXPECT_EQ(
      error_of([] { (void)YamlNode::load_string("a: &x {k: 1}\nb: *x\nc: {k: 2}\n", "ok.yaml"); }),
      "");
}

// An alias bomb expands to 10^9 nodes but is walked once per anchor: it loads at once.
TEST(YamlNode, AliasBombsAreWalkedOncePerAnchor) {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string p = "*a" + std::to_string(i - 1);
    text += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) text += ", " + p;
    text += "]\n";
  }
  EXPECT_EQ(error_of([&] { (void)YamlNode::load_string(text, "bomb.yaml"); }), "");
}

// A --set key path is keys separated by '.', with [digits] indices; anything else is an error
// located at the --set, never a silently different path.
TEST(YamlNode, MalformedOverridePathsAreErrors) {
  const auto error_for = [](const std::string& path) {
    return error_of([&] { (void)YamlNode::load_string(kDoc, "s.yaml", {{path, "1"}}); });
  };
  EXPECT_EQ(error_for("trial..dt"), "--set trial..dt: not a key path: an empty key");
  EXPECT_EQ(error_for("world.objects[1x].size"),
            "--set world.objects[1x].size: not a key path: '[1x]' is not a list index "
            "(expected [0], [1], ...)");
  EXPECT_EQ(error_for("world.objects[-1].size"),
            "--set world.objects[-1].size: not a key path: '[-1]' is not a list index "
            "(expected [0], [1], ...)");
  EXPECT_EQ(error_for(".trial"), "--set .trial: not a key path: it starts with '.'");
  EXPECT_EQ(error_for("trial."), "--set trial.: not a key path: it ends with '.'");
  EXPECT_EQ(error_for("world.objects[0"), "--set world.objects[0: not a key path: '[' without ']'");
  EXPECT_EQ(error_for("world.objects[0]size"),
            "--set world.objects[0]size: not a key path: expected '.' or '[' after ']'");
  EXPECT_EQ(error_for("world.objects[1].size"), "");
}

}  // namespace
}  // namespace telos::scenarios
