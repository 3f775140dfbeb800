// The log operator replays recorded raw signals through the same interface path.
#include "telos/models/operator/log_operator.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <charconv>
#include <sstream>

#include "models/operator/kinematic_harness.hpp"
#include "telos/models/operator/joystick_interface.hpp"
#include "telos/models/operator/sip_n_puff_interface.hpp"
#include "telos/models/operator/straight_line_reference.hpp"

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

std::string shortest(double x) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), x);
  return std::string(buf.data(), end);
}

std::string to_csv(const testing::TrialRecord& rec) {
  std::ostringstream out;
  out << "tick,axis_x,axis_y,axis_twist,button,pressure,goal\n";
  for (std::size_t t = 0; t < rec.signals.size(); ++t) {
    const DeviceSignal& s = rec.signals[t];
    out << t << ',' << shortest(s.axes[0]) << ',' << shortest(s.axes[1]) << ','
        << shortest(s.axes[2]) << ',' << (s.button ? 1 : 0) << ',' << shortest(s.pressure) << ','
        << rec.labels[t] << '\n';
  }
  return out.str();
}

TEST(LogOperator, ReplayingARecordedTrialReproducesTheInterfaceOutputs) {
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
    std::istringstream csv(to_csv(rec));
    const LogOperator replay(read_device_log(csv, "trial.csv"));
    ASSERT_EQ(replay.size(), rec.signals.size());
    RandomStream rng(0);
    TeleopState state = make_teleop_state(replay, *iface, rng);
    for (std::size_t t = 0; t < rec.signals.size(); ++t) {
      OperatorInput in;
      in.tick = static_cast<std::int64_t>(t);
      const auto out = teleop_step(replay, *iface, lines, in, &state, rng);
      ASSERT_EQ(out.op.signal, rec.signals[t]) << t;
      ASSERT_EQ(out.op.intended_goal, rec.labels[t]);
      ASSERT_EQ(out.interface.mode, rec.outputs[t].mode);
      ASSERT_EQ(out.interface.twist, rec.outputs[t].twist);
    }
    OperatorInput past;
    past.tick = static_cast<std::int64_t>(rec.signals.size());
    const auto end = teleop_step(replay, *iface, lines, past, &state, rng);
    EXPECT_EQ(end.op.status, OperatorStatus::kLogEnded);
    EXPECT_EQ(end.op.signal, DeviceSignal{});
  }
}

TEST(LogOperator, MalformedCellsAreReportedWithLineAndColumn) {
  const std::string header = "tick,axis_x,axis_y,axis_twist,button,pressure\n";
  auto read = [](const std::string& text) {
    std::istringstream in(text);
    return read_device_log(in, "log.csv");
  };
  EXPECT_THAT([&] { (void)read(header + "0,0.1,abc,0,0,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("log.csv:2:7: expected a number")));
  EXPECT_THAT([&] { (void)read(header + "0,0,0,0,0,0\n2,0,0,0,0,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("log.csv:3:1: expected tick 1")));
  EXPECT_THAT([&] { (void)read(header + "0,0,0,0,2,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("log.csv:2:9: button")));
  EXPECT_THAT([&] { (void)read(header + "0,0,0,0,0\n"); },
              ThrowsMessage<InputError>(HasSubstr("log.csv:2:10: expected 6 columns")));
  EXPECT_THAT([&] { (void)read("time,x\n"); },
              ThrowsMessage<InputError>(HasSubstr("log.csv:1:1: expected the header")));
}

TEST(LogOperator, OutOfRangeValuesAreRejectedByTheInterfaceAtTheirTick) {
  std::istringstream in(
      "tick,axis_x,axis_y,axis_twist,button,pressure\n0,0,0,0,0,0\n"
      "1,0,0,0,0,nan\n");
  const LogOperator replay(read_device_log(in, "log.csv"));
  const SipNPuffInterface snp;
  const StraightLineProvider lines;
  RandomStream rng(0);
  TeleopState state = make_teleop_state(replay, snp, rng);
  OperatorInput first;
  (void)teleop_step(replay, snp, lines, first, &state, rng);
  OperatorInput second;
  second.tick = 1;
  EXPECT_THAT([&] { (void)teleop_step(replay, snp, lines, second, &state, rng); },
              ThrowsMessage<InputError>(HasSubstr("sip-n-puff: tick 1: pressure = nan")));
}

}  // namespace
}  // namespace telos::models
