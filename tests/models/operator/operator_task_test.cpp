// Closed-loop behaviour of the simulated operator on a kinematic end effector: it completes
// goals with both interfaces, follows a change of intent, and the Sip-N-Puff costs more.
#include <gtest/gtest.h>

#include <numeric>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

using testing::ideal_params;
using testing::run_trial;
using testing::scene_goals;
using testing::scene_start;

SimulatedOperator make_operator(OperatorParams params, IntentSpec intent) {
  SimulatedOperatorConfig config;
  config.params = params;
  config.goals = scene_goals();
  config.intent = std::move(intent);
  return SimulatedOperator(std::move(config));
}

// 60 s at 100 Hz. The slowest ideal case (Sip-N-Puff, about 0.3 m on three axes at 0.15 m/s
// plus three rotations at 0.5 rad/s and about ten 0.6 s switches) needs well under half of it.
constexpr std::int64_t kMaxTicks = 6000;

TEST(OperatorTask, RationalOperatorCompletesEveryGoalWithBothInterfaces) {
  const JoystickInterface joystick;
  const SipNPuffInterface sip_n_puff;
  const StraightLineProvider lines;
  for (std::size_t g = 0; g < 3; ++g) {
    IntentDrawOptions intent;
    intent.initial_goal = g;
    const SimulatedOperator op = make_operator(ideal_params(), intent);
    for (const ControlInterface* iface : {static_cast<const ControlInterface*>(&joystick),
                                          static_cast<const ControlInterface*>(&sip_n_puff)}) {
      const auto rec = run_trial(op, *iface, lines, scene_start(), 7, kMaxTicks);
      EXPECT_TRUE(rec.completed) << iface->device_name() << " goal " << g << " after " << rec.ticks
                                 << " ticks";
      EXPECT_EQ(rec.final_goal, g);
      std::printf("%s goal %zu: %.2f s, %lld switches\n", std::string(iface->device_name()).c_str(),
                  g, static_cast<double>(rec.ticks) * 0.01,
                  static_cast<long long>(rec.mode_switches));
      EXPECT_EQ(rec.statuses.back(), OperatorStatus::kGrasping);
    }
  }
}

TEST(OperatorTask, ScriptedChangeOfIntentSwitchesLabelAtTsAndCompletesTheNewGoal) {
  const JoystickInterface joystick;
  const SipNPuffInterface sip_n_puff;
  const StraightLineProvider lines;
  // t_s = 1.5 s is tick 150 at dt = 0.01 s: the label is goal 0 up to tick 149, goal 2 from 150.
  const std::vector<ScriptedIntent> script = {{0, 0.0}, {2, 1.5}};
  const SimulatedOperator op = make_operator(ideal_params(), script);
  for (const ControlInterface* iface : {static_cast<const ControlInterface*>(&joystick),
                                        static_cast<const ControlInterface*>(&sip_n_puff)}) {
    const auto rec = run_trial(op, *iface, lines, scene_start(), 11, kMaxTicks);
    ASSERT_GT(rec.labels.size(), 151u);
    EXPECT_EQ(rec.labels[149], 0u);
    EXPECT_EQ(rec.labels[150], 2u);
    for (std::size_t t = 0; t < rec.labels.size(); ++t) EXPECT_EQ(rec.labels[t], t < 150 ? 0u : 2u);
    std::printf("%s: change of intent completed in %.2f s, %lld switches\n",
                std::string(iface->device_name()).c_str(), static_cast<double>(rec.ticks) * 0.01,
                static_cast<long long>(rec.mode_switches));
    EXPECT_TRUE(rec.completed) << iface->device_name();
    EXPECT_EQ(rec.final_goal, 2u);
    EXPECT_TRUE(within_tolerance(rec.final_pose, scene_goals()[2].pose));
  }
}

TEST(OperatorTask, SipNPuffNeedsMoreSwitchesAndMoreTimeThanJoystickOver50Seeds) {
  const JoystickInterface joystick;
  const SipNPuffInterface sip_n_puff;
  const StraightLineProvider lines;
  IntentDrawOptions intent;  // a uniform initial goal per seed, no change of intent
  const SimulatedOperator op = make_operator(OperatorParams::novice(), intent);
  double joystick_ticks = 0, sip_ticks = 0, joystick_switches = 0, sip_switches = 0;
  int joystick_done = 0, sip_done = 0;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const auto j = run_trial(op, joystick, lines, scene_start(), seed, kMaxTicks, false);
    const auto s = run_trial(op, sip_n_puff, lines, scene_start(), seed, kMaxTicks, false);
    joystick_ticks += static_cast<double>(j.ticks);
    sip_ticks += static_cast<double>(s.ticks);
    joystick_switches += static_cast<double>(j.mode_switches);
    sip_switches += static_cast<double>(s.mode_switches);
    joystick_done += j.completed ? 1 : 0;
    sip_done += s.completed ? 1 : 0;
  }
  RecordProperty("joystick_mean_s", std::to_string(joystick_ticks / 50 * 0.01));
  RecordProperty("sip_n_puff_mean_s", std::to_string(sip_ticks / 50 * 0.01));
  std::printf(
      "joystick: %.2f s, %.1f switches, %d/50 done; sip-n-puff: %.2f s, %.1f switches, "
      "%d/50 done\n",
      joystick_ticks / 50 * 0.01, joystick_switches / 50, joystick_done, sip_ticks / 50 * 0.01,
      sip_switches / 50, sip_done);
  EXPECT_EQ(joystick_done, 50);
  EXPECT_EQ(sip_done, 50);
  EXPECT_GT(sip_switches, joystick_switches);
  EXPECT_GT(sip_ticks, joystick_ticks);
}

}  // namespace
}  // namespace telos::models
