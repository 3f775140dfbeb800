#include "telos/core/input_error.hpp"

#include <gtest/gtest.h>

namespace telos {
namespace {

TEST(InputError, MessageStartsWithTheLocation) {
  const InputError e({"scene.yaml", 12, 5}, "trial.dt: expected a positive number");
  EXPECT_STREQ(e.what(), "scene.yaml:12:5: trial.dt: expected a positive number");
  EXPECT_EQ(e.message(), "trial.dt: expected a positive number");
  EXPECT_EQ(*e.where().line, 12);
}

TEST(InputError, TickLocationsAndBareMessages) {
  const InputError tick({"joystick", std::nullopt, std::nullopt, 350}, "axis x is NaN");
  EXPECT_STREQ(tick.what(), "joystick: tick 350: axis x is NaN");
  const InputError line_only({"log.csv", 3}, "t: expected a number");
  EXPECT_STREQ(line_only.what(), "log.csv:3: t: expected a number");
  const InputError bare("something");
  EXPECT_STREQ(bare.what(), "something");
}

}  // namespace
}  // namespace telos
