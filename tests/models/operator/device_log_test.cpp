// The one raw device-log format: its reader's located errors, the tick selection shared by the
// device-log operator and the HIL recorded input, and the writer's round trip.
#include "telos/models/operator/device_log.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <vector>

#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kDt = 0.01;
const std::string kHeader = "t_s,x,y,twist,mode_button,pressure\n";

DeviceLog read(const std::string& text) {
  std::istringstream in(text);
  return read_device_log(in, "log.csv");
}

TEST(DeviceLog, ReadsRowsAndOptionalGoalLabels) {
  const DeviceLog plain = read(kHeader + "0,0.5,-1,0.25,1,0\r\n\n0.125,0,0,0,0,-0.75\n");
  ASSERT_EQ(plain.rows.size(), 2u);
  EXPECT_FALSE(plain.labelled);
  EXPECT_EQ(plain.source, "log.csv");
  EXPECT_EQ(plain.rows[0].signal.axes[0], 0.5);
  EXPECT_EQ(plain.rows[0].signal.axes[1], -1.0);
  EXPECT_EQ(plain.rows[0].signal.axes[2], 0.25);
  EXPECT_TRUE(plain.rows[0].signal.button);
  EXPECT_EQ(plain.rows[1].t_s, 0.125);
  EXPECT_EQ(plain.rows[1].signal.pressure, -0.75);
  EXPECT_EQ(plain.rows[1].line, 4);  // the blank line 3 is skipped, not renumbered
  const DeviceLog labelled =
      read("t_s,x,y,twist,mode_button,pressure,goal\n0,0,0,0,0,0,cup_left\n");
  EXPECT_TRUE(labelled.labelled);
  EXPECT_EQ(labelled.rows[0].goal, "cup_left");
  EXPECT_EQ(labelled.rows[0].goal_column, 13);
}

TEST(DeviceLog, BadInputIsReportedWithLineAndColumn) {
  const auto fails_with = [](const std::string& text, const std::string& message) {
    EXPECT_THAT([&] { (void)read(text); }, ThrowsMessage<InputError>(HasSubstr(message))) << text;
  };
  fails_with("", "log.csv:1:1: empty device log");
  fails_with("tick,axis_x\n", "log.csv:1:1: expected the header 't_s,x,y,twist,mode_button");
  fails_with(kHeader + "0,0.1,abc,0,0,0\n", "log.csv:2:7: y: expected a finite number, got 'abc'");
  fails_with(kHeader + "0,nan,0,0,0,0\n", "log.csv:2:3: x: expected a finite number");
  fails_with(kHeader + "0,0,0,1.5,0,0\n",
             "log.csv:2:7: twist: expected a value in [-1, 1], got 1.5");
  fails_with(kHeader + "0,0,0,0,0,-2\n", "log.csv:2:11: pressure: expected a value in [-1, 1]");
  fails_with(kHeader + "0,0,0,0,0.5,0\n", "log.csv:2:9: mode_button: expected 0 or 1, got '0.5'");
  fails_with(kHeader + "0,0,0,0,0\n", "log.csv:2:10: expected 6 columns, got 5");
  fails_with(kHeader + "0,0,0,0,0,0,x\n", "log.csv:2:13: expected 6 columns, got more");
  fails_with(kHeader + "0.1,0,0,0,0,0\n0.1,0,0,0,0,0\n",
             "log.csv:3:1: t_s: expected times increasing from 0, got 0.1 after 0.1");
  fails_with(kHeader + "-0.5,0,0,0,0,0\n", "log.csv:2:1: t_s: expected times increasing from 0");
  fails_with("t_s,x,y,twist,mode_button,pressure,goal\n0,0,0,0,0,0,\n",
             "log.csv:2:13: goal: expected a goal name");
  fails_with(kHeader, "log.csv: the device log has no rows");
  EXPECT_THAT([] { (void)read_device_log(std::filesystem::path("/nonexistent/session.csv")); },
              ThrowsMessage<InputError>(HasSubstr("/nonexistent/session.csv: cannot open")));
}

DeviceLogRow row(double t_s, double x, bool button) {
  DeviceLogRow r;
  r.t_s = t_s;
  r.signal.axes[0] = x;
  r.signal.button = button;
  return r;
}

TEST(DeviceLog, ATickPlaysTheNewestRowAtOrBeforeItsTimeWithinANanosecond) {
  DeviceLog log;
  // 0.02 + 0.5e-9 counts as at tick 2 (within the tolerance); 0.03 + 2e-9 is after tick 3.
  log.rows = {row(0.005, 0.1, false), row(0.02 + 0.5e-9, 0.2, false), row(0.03 + 2e-9, 0.3, false)};
  const DeviceLogTick before = log.at_tick(0, kDt);
  EXPECT_EQ(before.row, DeviceLogTick::kNoRow) << "neutral before the first row";
  EXPECT_EQ(before.signal, DeviceSignal{});
  EXPECT_FALSE(before.ended);
  EXPECT_EQ(log.at_tick(1, kDt).signal.axes[0], 0.1);
  EXPECT_EQ(log.at_tick(2, kDt).row, 1u);
  EXPECT_EQ(log.at_tick(3, kDt).row, 1u);
  EXPECT_EQ(log.at_tick(4, kDt).row, 2u);
  // The last row holds through t_last + dt (tick 4: 0.04 <= 0.04 + 2e-9); after that
  // (tick 5) the log has played out.
  EXPECT_FALSE(log.at_tick(4, kDt).ended);
  const DeviceLogTick end = log.at_tick(5, kDt);
  EXPECT_TRUE(end.ended);
  EXPECT_EQ(end.signal, DeviceSignal{});
  EXPECT_EQ(end.presses, 0);
}

TEST(DeviceLog, PressesOfRowsDenserThanTicksAreNotLost) {
  DeviceLog log;
  // Between tick 0 and tick 1: down, up, down, up — two presses, the button up at tick 1.
  log.rows = {row(0.0, 0.0, false),  row(0.002, 0.0, true),  row(0.004, 0.0, false),
              row(0.006, 0.0, true), row(0.008, 0.0, false), row(0.02, 0.0, true),
              row(0.03, 0.0, true)};
  EXPECT_EQ(log.at_tick(0, kDt).presses, 0);
  const DeviceLogTick dense = log.at_tick(1, kDt);
  EXPECT_EQ(dense.presses, 2);
  EXPECT_FALSE(dense.signal.button);
  EXPECT_EQ(log.at_tick(2, kDt).presses, 1);
  EXPECT_EQ(log.at_tick(3, kDt).presses, 0) << "held, not pressed again";
  EXPECT_TRUE(log.at_tick(3, kDt).signal.button);
  DeviceLog first_down;
  first_down.rows = {row(0.0, 0.0, true)};
  EXPECT_EQ(first_down.at_tick(0, kDt).presses, 1) << "a log may start with the button down";
}

// Properties: at_tick is a function of the tick (the same tick twice, in any order, gives the
// same answer), the played row never goes back, and the presses over a run of ticks are the
// rising edges of the whole log.
RC_GTEST_PROP(DeviceLog, TickSelectionIsPureMonotoneAndCountsEveryPress, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 40);
  const auto gaps = *rc::gen::container<std::vector<int>>(n, rc::gen::inRange(1, 25));
  const auto buttons = *rc::gen::container<std::vector<bool>>(n, rc::gen::arbitrary<bool>());
  DeviceLog log;
  int at_ms = *rc::gen::inRange(0, 30);
  for (std::size_t i = 0; i < n; ++i) {
    log.rows.push_back(row(at_ms * 1e-3, 0.0, buttons[i]));
    at_ms += gaps[i];
  }
  int edges = 0;
  for (std::size_t i = 0; i < n; ++i) edges += buttons[i] && (i == 0 || !buttons[i - 1]) ? 1 : 0;
  int presses = 0;
  std::size_t last_row = 0;
  bool seen = false;
  std::int64_t tick = 0;
  for (;; ++tick) {
    const DeviceLogTick now = log.at_tick(tick, kDt);
    const DeviceLogTick again = log.at_tick(tick, kDt);
    RC_ASSERT(now.signal == again.signal && now.presses == again.presses && now.row == again.row);
    if (now.ended) break;
    presses += now.presses;
    if (now.row != DeviceLogTick::kNoRow) {
      RC_ASSERT(!seen || now.row >= last_row);
      last_row = now.row;
      seen = true;
    }
  }
  RC_ASSERT(presses == edges);
  RC_ASSERT(last_row == n - 1);
}

// A recorded session's ticks written with write_device_log_tick read back tick for tick: each
// tick plays its own signal, with the presses the joystick interface counts from it (its press
// count, or one for the button going down), however many presses a tick holds and whether the
// button was already down; a tick of at most that one press is one row at the tick's time.
RC_GTEST_PROP(DeviceLog, WrittenTicksReplayTheirSignalsAndEveryPress, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 30);
  const auto first_tick = *rc::gen::inRange<std::int64_t>(0, 100000);  // up to 1000 s in
  std::ostringstream out;
  write_device_log_header(out, false);
  std::vector<DeviceSignal> written;
  std::vector<int> expected;
  std::vector<bool> one_row;
  bool button = false;
  for (std::size_t i = 0; i < n; ++i) {
    DeviceSignal s;
    s.axes[0] = *rc::gen::inRange(-100, 101) / 100.0;
    s.button = *rc::gen::arbitrary<bool>();
    s.presses = *rc::gen::inRange(0, 4);
    const int rising = s.button && !button ? 1 : 0;
    expected.push_back(std::max(s.presses, rising));
    one_row.push_back(expected.back() == rising);
    const auto tick = first_tick + static_cast<std::int64_t>(i);
    button = write_device_log_tick(out, static_cast<double>(tick) * kDt, s, button, "");
    RC_ASSERT(button == s.button);
    written.push_back(s);
  }
  const DeviceLog log = read(out.str());
  std::size_t previous_row = DeviceLogTick::kNoRow;
  for (std::size_t i = 0; i < n; ++i) {
    const auto tick = first_tick + static_cast<std::int64_t>(i);
    const DeviceLogTick now = log.at_tick(tick, kDt);
    RC_ASSERT(!now.ended);
    RC_ASSERT(now.presses == expected[i]);
    DeviceSignal played = written[i];
    played.presses = 0;  // a row holds the button; the tick counts the presses
    RC_ASSERT(now.signal == played);
    if (one_row[i]) {
      RC_ASSERT(now.row == previous_row + 1);  // kNoRow + 1 == 0 at the first tick
      RC_ASSERT(log.rows[now.row].t_s == static_cast<double>(tick) * kDt);
    }
    previous_row = now.row;
  }
  RC_ASSERT(previous_row == log.rows.size() - 1);
}

RC_GTEST_PROP(DeviceLog, WrittenRowsReadBackToTheSameBits, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 20);
  std::ostringstream out;
  write_device_log_header(out, true);
  std::vector<DeviceSignal> written;
  for (std::size_t i = 0; i < n; ++i) {
    DeviceSignal s;
    for (double& a : s.axes) a = *rc::gen::inRange(-1000000, 1000001) / 1e6 / 3.0;
    s.button = *rc::gen::arbitrary<bool>();
    s.pressure = *rc::gen::inRange(-1000000, 1000001) / 1e6;
    write_device_log_row(out, static_cast<double>(i) * kDt, s, "g" + std::to_string(i % 3));
    written.push_back(s);
  }
  const DeviceLog log = read(out.str());
  RC_ASSERT(log.labelled);
  RC_ASSERT(log.rows.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    RC_ASSERT(log.rows[i].signal == written[i]);
    RC_ASSERT(log.rows[i].t_s == static_cast<double>(i) * kDt);
    RC_ASSERT(log.rows[i].goal == "g" + std::to_string(i % 3));
    RC_ASSERT(log.at_tick(static_cast<std::int64_t>(i), kDt).row == i);
  }
}

}  // namespace
}  // namespace telos::models
