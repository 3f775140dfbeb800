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

}  // namespace
}  // namespace telos::scenarios
