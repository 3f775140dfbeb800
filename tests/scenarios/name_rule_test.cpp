#include "telos/scenarios/name_rule.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>

#include "support/input_error_text.hpp"

namespace telos::scenarios {
namespace {

using telos::test::error_of;
using ::testing::HasSubstr;

constexpr std::string_view kAllowed =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_.-";

TEST(NameRule, AcceptsPlainWordsAndNamesWhatIsWrong) {
  for (const char* ok : {"cup_left", "task2-joystick", "a", "v1.2", "x-"}) {
    EXPECT_EQ(name_problem(ok), std::nullopt) << ok;
  }
  EXPECT_EQ(*name_problem("cup,left"),
            "expected a name of 1 to 64 characters from A-Z a-z 0-9 _ . - not starting with '.', "
            "got 'cup,left'");
  EXPECT_THAT(*name_problem(std::string("a\0b", 3)), HasSubstr("got 'a\\x00b'"));
  for (const char* bad : {"", ".", "..", ".hidden", "../../escaped", "/abs", "a b", "a/b"}) {
    EXPECT_NE(name_problem(bad), std::nullopt) << bad;
  }
  EXPECT_EQ(name_problem(std::string(64, 'x')), std::nullopt);
  EXPECT_NE(name_problem(std::string(65, 'x')), std::nullopt);
}

TEST(NameRule, ReadNameFailsAtTheNode) {
  const auto root = YamlNode::load_string("name: \"cup,left\"\n", "n.yaml");
  EXPECT_EQ(error_of([&] { (void)read_name(root.at("name")); }),
            "n.yaml:1:7: name: expected a name of 1 to 64 characters from A-Z a-z 0-9 _ . - not "
            "starting with '.', got 'cup,left'");
}

// Exactly the names built from the allowed characters, not starting with '.', of 1 to 64
// characters pass; one other character anywhere fails.
RC_GTEST_PROP(NameRule, AllowedCharactersExactly, ()) {
  const auto length = *rc::gen::inRange<std::size_t>(1, 65);
  std::string name;
  for (std::size_t i = 0; i < length; ++i) {
    name += kAllowed[*rc::gen::inRange<std::size_t>(0, kAllowed.size())];
  }
  RC_ASSERT(name_problem(name).has_value() == (name.front() == '.'));
  const char other = *rc::gen::suchThat(rc::gen::arbitrary<char>(), [](char c) {
    return kAllowed.find(c) == std::string_view::npos;
  });
  std::string bad = name;
  bad.insert(*rc::gen::inRange<std::size_t>(0, name.size() + 1), 1, other);
  RC_ASSERT(name_problem(bad).has_value());
}

}  // namespace
}  // namespace telos::scenarios
