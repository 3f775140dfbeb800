// Intent schedules: scripted labels switch exactly at t_s; drawn changes follow the options.
#include "telos/models/operator/intent_schedule.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

TEST(IntentSchedule, ScriptedLabelSwitchesExactlyAtTs) {
  const Clock clock(0.01);
  const std::vector<ScriptedIntent> script = {{1, 0.0}, {0, 2.37}, {2, 5.0}};
  const auto s = IntentSchedule::scripted(script, 3, clock, "test");
  // 2.37 s / 0.01 s = tick 237; 5.0 s = tick 500.
  EXPECT_EQ(s.goal_at(0), 1u);
  EXPECT_EQ(s.goal_at(236), 1u);
  EXPECT_EQ(s.goal_at(237), 0u);
  EXPECT_EQ(s.goal_at(499), 0u);
  EXPECT_EQ(s.goal_at(500), 2u);
  EXPECT_EQ(s.goal_at(1000000), 2u);
  EXPECT_EQ(s.changes(), 2u);
}

TEST(IntentSchedule, ScriptErrorsNameTheEntry) {
  const Clock clock(0.01);
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const std::vector<ScriptedIntent> late_start = {{0, 0.5}};
  EXPECT_THAT([&] { (void)IntentSchedule::scripted(late_start, 2, clock, "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("s.yaml: intent.script[0].time_s")));
  const std::vector<ScriptedIntent> bad_goal = {{0, 0.0}, {3, 1.0}};
  EXPECT_THAT([&] { (void)IntentSchedule::scripted(bad_goal, 3, clock, "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("intent.script[1].goal")));
  const std::vector<ScriptedIntent> same_goal = {{0, 0.0}, {0, 1.0}};
  EXPECT_THAT([&] { (void)IntentSchedule::scripted(same_goal, 3, clock, "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("intent.script[1].goal")));
  const std::vector<ScriptedIntent> backwards = {{0, 0.0}, {1, 2.0}, {0, 1.0}};
  EXPECT_THAT([&] { (void)IntentSchedule::scripted(backwards, 3, clock, "s.yaml"); },
              ThrowsMessage<InputError>(HasSubstr("intent.script[2].time_s")));
}

TEST(IntentSchedule, DrawnWithoutChangeKeepsTheGivenGoal) {
  IntentDrawOptions o;
  o.initial_goal = 2;
  o.change_probability = 0.0;
  RandomStream rng(5);
  const auto s = IntentSchedule::drawn(o, 3, Clock(0.01), "test", rng);
  EXPECT_EQ(s.changes(), 0u);
  EXPECT_EQ(s.goal_at(99999), 2u);
}

TEST(IntentSchedule, DrawnOptionErrorsNameTheKey) {
  IntentDrawOptions o;
  o.change_probability = 1.5;
  RandomStream rng(1);
  EXPECT_THAT(
      [&] { (void)IntentSchedule::drawn(o, 3, Clock(0.01), "x", rng); },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("intent.change_probability")));
  o = {};
  o.initial_goal = 3;
  EXPECT_THAT([&] { (void)IntentSchedule::drawn(o, 3, Clock(0.01), "x", rng); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("intent.initial_goal")));
}

// With p = 1 the change happens inside the window, to a different goal.
RC_GTEST_PROP(IntentSchedule, DrawnChangeLiesInTheWindowAndChangesGoal, (std::uint64_t seed)) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 7);
  IntentDrawOptions o;
  o.change_probability = 1.0;
  o.nominal_duration_s = 20.0;
  o.change_window_begin = 0.25;
  o.change_window_end = 0.5;
  RandomStream rng(seed);
  const auto s = IntentSchedule::drawn(o, n, Clock(0.01), "prop", rng);
  RC_ASSERT(s.changes() == 1u);
  const auto seg = s.segments();
  RC_ASSERT(seg[0].goal < n);
  RC_ASSERT(seg[1].goal < n);
  RC_ASSERT(seg[0].goal != seg[1].goal);
  RC_ASSERT(seg[1].start_tick >= 500);   // 0.25 × 20 s = 5 s
  RC_ASSERT(seg[1].start_tick <= 1000);  // 0.5 × 20 s = 10 s
  RC_ASSERT(s.goal_at(seg[1].start_tick - 1) == seg[0].goal);
  RC_ASSERT(s.goal_at(seg[1].start_tick) == seg[1].goal);
}

TEST(IntentSchedule, DrawnChangeFrequencyFollowsTheProbability) {
  IntentDrawOptions o;
  o.change_probability = 0.3;
  int changes = 0;
  std::array<int, 3> first{};
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    RandomStream rng(seed);
    const auto s = IntentSchedule::drawn(o, 3, Clock(0.01), "test", rng);
    changes += static_cast<int>(s.changes());
    ++first[s.segments()[0].goal];
  }
  // Binomial(2000, 0.3): mean 600, s.d. 20.5; 4 s.d. either side.
  EXPECT_NEAR(changes, 600, 82);
  // Uniform initial goal: each ≈ 667 with s.d. 21.
  for (const int f : first) EXPECT_NEAR(f, 667, 85);
}

}  // namespace
}  // namespace telos::models
