// The device-log operator replays recorded raw signals through the same interface path a real
// device takes: a recorded trial's outputs come back tick for tick, a copied state replays the
// same samples, and the true goal comes from the labels or the scenario's schedule.
#include "telos/models/operator/device_log_operator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "models/operator/kinematic_harness.hpp"
#include "telos/core/input_error.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTick = Clock::kDefaultDt;

std::string to_csv(const testing::TrialRecord& rec, const std::vector<Goal>& goals) {
  std::ostringstream out;
  write_device_log_header(out, true);
  for (std::size_t t = 0; t < rec.signals.size(); ++t) {
    write_device_log_row(out, static_cast<double>(t) * kTick, rec.signals[t],
                         goals[rec.labels[t]].name);
  }
  return out.str();
}

DeviceLog read_log(const std::string& text) {
  std::istringstream in(text);
  return read_device_log(in, "trial.csv");
}

TEST(DeviceLogOperator, ReplayingARecordedTrialReproducesTheInterfaceOutputs) {
  const JoystickInterface joystick;
  const SipNPuffInterface sip_n_puff;
  const StraightLineProvider lines;
  SimulatedOperatorConfig config;
  config.goals = testing::scene_goals();
  config.intent = std::vector<ScriptedIntent>{{0, 0.0}, {1, 2.0}};
  const SimulatedOperator sim(config);
  for (const ControlInterface* iface : {static_cast<const ControlInterface*>(&joystick),
                                        static_cast<const ControlInterface*>(&sip_n_puff)}) {
    const auto rec = testing::run_trial(sim, *iface, lines, testing::scene_start(), 5, 800);
    const DeviceLogOperator replay(read_log(to_csv(rec, config.goals)), config.goals, kTick,
                                   nullptr);
    ASSERT_EQ(replay.log().rows.size(), rec.signals.size());
    RandomStream rng(0);
    TeleopState state = make_teleop_state(replay, *iface, rng);
    int switches = 0;
    for (std::size_t t = 0; t < rec.signals.size(); ++t) {
      OperatorInput in;
      in.tick = static_cast<std::int64_t>(t);
      const auto out = teleop_step(replay, *iface, lines, in, &state, rng);
      // The log's raw channels, and its press count: one at each press the operator held.
      DeviceSignal played = out.op.signal;
      const bool pressed = rec.signals[t].button && (t == 0 || !rec.signals[t - 1].button);
      ASSERT_EQ(played.presses, pressed ? 1 : 0) << t;
      played.presses = 0;
      ASSERT_EQ(played, rec.signals[t]) << t;
      ASSERT_EQ(out.op.intended_goal, rec.labels[t]) << t;
      ASSERT_EQ(out.op.status, OperatorStatus::kMoving) << t;
      ASSERT_EQ(out.interface.mode, rec.outputs[t].mode) << t;
      ASSERT_EQ(out.interface.twist, rec.outputs[t].twist) << t;
      switches += out.interface.mode_switched ? 1 : 0;
    }
    EXPECT_GT(switches, 0) << "the recorded trial switched modes";
    EXPECT_EQ(state.op.schedule.goal_at(250), 1u) << "the labels' change of intent at 2 s";
    // The last row holds one tick more, then the log has played out.
    OperatorInput held;
    held.tick = static_cast<std::int64_t>(rec.signals.size());
    EXPECT_EQ(teleop_step(replay, *iface, lines, held, &state, rng).op.status,
              OperatorStatus::kMoving);
    OperatorInput past;
    past.tick = held.tick + 1;
    const auto end = teleop_step(replay, *iface, lines, past, &state, rng);
    EXPECT_EQ(end.op.status, OperatorStatus::kLogEnded);
    EXPECT_EQ(end.op.signal, DeviceSignal{});
    EXPECT_EQ(end.op.intended_goal, rec.labels.back());
  }
}

// A device log replayed through the joystick, over the scene's goals, with a simulated
// operator's intent schedule (the log has no labels); `step` runs the next tick.
struct JoystickReplay {
  static SimulatedOperatorConfig schedule_of(const std::vector<Goal>& goals) {
    SimulatedOperatorConfig config;
    config.goals = goals;
    return config;
  }
  explicit JoystickReplay(DeviceLog log)
      : op(std::move(log), goals, kTick, std::make_unique<SimulatedOperator>(schedule_of(goals))),
        state(make_teleop_state(op, joystick, rng)) {}
  TeleopOutput step(std::int64_t tick, TeleopState* s, RandomStream* r) const {
    OperatorInput in;
    in.tick = tick;
    return teleop_step(op, joystick, lines, in, s, *r);
  }
  TeleopOutput step(std::int64_t tick) { return step(tick, &state, &rng); }

  const std::vector<Goal> goals = testing::scene_goals();
  const JoystickInterface joystick;
  const StraightLineProvider lines;
  RandomStream rng{3};
  const DeviceLogOperator op;
  TeleopState state;
};

// The kernel's contract: a copied context is a snapshot. Copy the operator's state mid-log, step
// both: the same samples, presses included, however far each has gone.
TEST(DeviceLogOperator, ACopiedStateReplaysTheSameSamples) {
  JoystickReplay replay(read_log(
      "t_s,x,y,twist,mode_button,pressure\n0,0,0,0,0,0\n0.021,0.5,0,0,0,0\n0.024,0.5,0,0,1,0\n"
      "0.027,0.5,0,0,0,0\n0.05,-0.25,0,0,1,0\n0.08,0,0,0,0,0\n"));
  for (std::int64_t t = 0; t < 3; ++t) (void)replay.step(t);
  RandomStream rng_copy = replay.rng;
  TeleopState copy = replay.state;
  std::vector<TeleopOutput> a;
  std::vector<TeleopOutput> b;
  for (std::int64_t t = 3; t < 11; ++t) a.push_back(replay.step(t));
  for (std::int64_t t = 3; t < 11; ++t) b.push_back(replay.step(t, &copy, &rng_copy));
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].op.signal, b[i].op.signal) << i;
    EXPECT_EQ(a[i].op.status, b[i].op.status) << i;
    EXPECT_EQ(a[i].interface.mode, b[i].interface.mode) << i;
  }
  // Tick 3 passes 0.021 (stick), 0.024 (press) and 0.027 (release): the press reaches the
  // interface as the button down at tick 3 although the newest row has it up.
  EXPECT_EQ(a[0].op.signal.axes[0], 0.5);
  EXPECT_TRUE(a[0].op.signal.button);
  EXPECT_TRUE(a[0].interface.mode_switched);
  EXPECT_FALSE(a[1].op.signal.button);
  EXPECT_TRUE(a[2].interface.mode_switched) << "0.05: the second press";
  EXPECT_EQ(a[5].op.status, OperatorStatus::kMoving) << "tick 8 plays the last row";
  EXPECT_EQ(a[6].op.status, OperatorStatus::kMoving) << "tick 9: one tick after it";
  EXPECT_EQ(a[7].op.status, OperatorStatus::kLogEnded) << "tick 10: played out";
  EXPECT_EQ(replay.state.interface.mode_switches, 2);
}

// docs/hardware.md: each press counts once, even one shorter than a tick, so two presses between
// two ticks are two mode switches at the interface, and a release and press between two ticks
// with the button held at both is one.
TEST(DeviceLogOperator, TwoPressesWithinOneTickAreTwoModeSwitches) {
  JoystickReplay replay(read_log(
      "t_s,x,y,twist,mode_button,pressure\n0,0,0,0,0,0\n0.012,0,0,0,1,0\n0.014,0,0,0,0,0\n"
      "0.016,0,0,0,1,0\n0.018,0,0,0,0,0\n0.03,0,0,0,1,0\n0.035,0,0,0,0,0\n0.038,0,0,0,1,0\n"
      "0.05,0,0,0,1,0\n"));
  std::vector<ControlMode> modes;
  std::vector<std::int64_t> switches;
  for (std::int64_t t = 0; t <= 5; ++t) {
    modes.push_back(replay.step(t).interface.mode);
    switches.push_back(replay.state.interface.mode_switches);
  }
  // Tick 2 (0.02 s) passes both presses of 0.012–0.018: translation → wrist → finger. Tick 3
  // holds the press of 0.03; tick 4 passes its release and a new press (held at ticks 3 and 4).
  EXPECT_EQ(modes[1], ControlMode::kTranslation);
  EXPECT_EQ(modes[2], ControlMode::kFinger);
  EXPECT_EQ(switches[2], 2);
  EXPECT_EQ(modes[3], ControlMode::kTranslation);
  EXPECT_EQ(modes[4], ControlMode::kWrist);
  EXPECT_EQ(modes[5], ControlMode::kWrist) << "held: no new press";
  EXPECT_EQ(switches[5], 4);
}

TEST(DeviceLogOperator, WithoutLabelsTheScenariosScheduleIsTheTruth) {
  const std::vector<Goal> goals = testing::scene_goals();
  SimulatedOperatorConfig config;
  config.goals = goals;
  config.intent = std::vector<ScriptedIntent>{{2, 0.0}, {0, 0.05}};
  const DeviceLogOperator op(read_log("t_s,x,y,twist,mode_button,pressure\n0,0,0,0,0,0\n"), goals,
                             kTick, std::make_unique<SimulatedOperator>(config));
  RandomStream rng(1);
  OperatorState state = op.initial_state(rng);
  EXPECT_EQ(state.schedule.goal_at(4), 2u);
  EXPECT_EQ(state.schedule.goal_at(5), 0u);
  EXPECT_THAT(
      [&] {
        (void)DeviceLogOperator(read_log("t_s,x,y,twist,mode_button,pressure\n0,0,0,0,0,0\n"),
                                goals, kTick, nullptr);
      },
      ThrowsMessage<InputError>(HasSubstr("needs the scenario's intent schedule")));
}

TEST(DeviceLogOperator, LabelsBecomeAScheduleOnTheTicksThatPlayTheirRows) {
  const std::vector<Goal> goals = testing::scene_goals();
  const std::string header = "t_s,x,y,twist,mode_button,pressure,goal\n";
  // bowl from 0.032 s: first played at tick 4; the can at 0.051 and cup at 0.055 are both first
  // played at tick 6, where the cup (the newer row) wins.
  const DeviceLogOperator op(read_log(header + "0.01,0,0,0,0,0,cup\n0.032,0,0,0,0,0,bowl\n"
                                               "0.051,0,0,0,0,0,can\n0.055,0,0,0,0,0,cup\n"),
                             goals, kTick, nullptr);
  RandomStream rng(1);
  const OperatorState state = op.initial_state(rng);
  EXPECT_EQ(state.schedule.goal_at(0), 0u) << "before the first row: its label";
  EXPECT_EQ(state.schedule.goal_at(3), 0u);
  EXPECT_EQ(state.schedule.goal_at(4), 1u);
  EXPECT_EQ(state.schedule.goal_at(5), 1u);
  EXPECT_EQ(state.schedule.goal_at(6), 0u);
  EXPECT_EQ(state.schedule.goal_at(100), 0u);
  // A row no trial reaches changes nothing it plays (and converts without overflow).
  const DeviceLogOperator far(read_log(header + "0,0,0,0,0,0,cup\n1e300,0,0,0,0,0,can\n"), goals,
                              kTick, nullptr);
  EXPECT_EQ(far.initial_state(rng).schedule.goal_at(1000000), 0u);
  EXPECT_THAT(
      [&] {
        (void)DeviceLogOperator(read_log(header + "0,0,0,0,0,0,cup\n0.5,0,0,0,0,0,mug\n"), goals,
                                kTick, nullptr);
      },
      ThrowsMessage<InputError>(
          HasSubstr("trial.csv:3:15: goal: no goal called 'mug'; expected one of: cup, bowl")));
}

}  // namespace
}  // namespace telos::models
