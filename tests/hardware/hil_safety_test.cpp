// Every way out of a hardware-in-the-loop run stops the arm: an exception inside a tick, a stop
// signal, an impossible state from the driver, and a bridge destroyed mid-run. Against an
// in-process driver on a fake clock, through the real wire format.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <limits>
#include <stdexcept>
#include <string>

#include "fake_wall_clock.hpp"
#include "in_process_link.hpp"
#include "telos/core/input_error.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/state_check.hpp"

namespace telos::hardware {
namespace {

using testing::FakeWallClock;
using testing::InProcessLink;

struct SafetyRig {
  SafetyRig()
      : driver(ArmDriverOptions{}), link(driver), bridge(link, BridgeOptions{}), pacer({}, clock) {
    clock.on_sleep = [this] { link.driver_tick(); };
  }
  HilResult run(std::int64_t ticks, const HilStep& step, const std::atomic<int>* flag = nullptr) {
    return run_hil(pacer, bridge, {.max_ticks = ticks, .stop_signal = flag}, step);
  }
  FakeWallClock clock;
  ArmDriver driver;
  InProcessLink link;
  Bridge bridge;
  Pacer pacer;
};

HilCommand moving_command() {
  HilCommand c;
  c.velocity = {0.1, 0, 0, 0, 0, 0};
  return c;
}

// The last `repeats` commands are stop commands of zero velocity, and the driver holds zero.
void expect_stopped(SafetyRig& rig, int repeats = 3) {
  ASSERT_GE(rig.link.sent.size(), static_cast<std::size_t>(repeats));
  for (std::size_t i = rig.link.sent.size() - repeats; i < rig.link.sent.size(); ++i) {
    EXPECT_NE(rig.link.sent[i].flags & command_flags::kStop, 0);
    for (const double v : rig.link.sent[i].velocity) EXPECT_EQ(v, 0.0);
  }
  rig.link.driver_tick();
  for (const double v : rig.driver.applied_velocity()) EXPECT_EQ(v, 0.0);
  EXPECT_NE(rig.driver.status() & driver_status::kStopped, 0);
}

TEST(HilSafety, AnExceptionInsideATickStopsTheArmAndIsReported) {
  SafetyRig rig;
  const HilResult r = rig.run(1000, [](const HilTickInput& in) {
    if (in.tick == 25) throw InputError({"interface"}, "an impossible mode");
    return moving_command();
  });
  EXPECT_EQ(r.stop, HilStop::kControllerFailed);
  EXPECT_NE(r.message.find("an impossible mode"), std::string::npos) << r.message;
  EXPECT_EQ(r.kernel_ticks, 26);
  EXPECT_EQ(r.bridge.stop_commands, 3U);
  expect_stopped(rig);
}

TEST(HilSafety, AStopSignalEndsTheRunAsInterruptedWithStops) {
  SafetyRig rig;
  std::atomic<int> flag{0};
  const HilResult r = rig.run(
      1000,
      [&](const HilTickInput& in) {
        if (in.tick == 40) flag.store(SIGTERM);
        return moving_command();
      },
      &flag);
  EXPECT_EQ(r.stop, HilStop::kInterrupted);
  EXPECT_EQ(r.signal, SIGTERM);
  // The flag is read at the start of a tick: tick 40 ran to its end, tick 41 never began.
  EXPECT_EQ(r.kernel_ticks, 41);
  EXPECT_EQ(r.status_text(), "interrupted (signal " + std::to_string(SIGTERM) + ")");
  expect_stopped(rig);
}

TEST(HilSafety, ABridgeDestroyedMidRunStopsTheArm) {
  ArmDriver driver(ArmDriverOptions{});
  InProcessLink link(driver);
  {
    Bridge bridge(link, BridgeOptions{});
    bridge.send(0, {0.1, 0, 0, 0, 0, 0}, 0.0);
    ASSERT_EQ(link.sent.size(), 1U);
  }
  ASSERT_EQ(link.sent.size(), 4U);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NE(link.sent[i].flags & command_flags::kStop, 0);
  {
    Bridge idle(link, BridgeOptions{});  // never commanded anything: nothing to stop
  }
  EXPECT_EQ(link.sent.size(), 4U);
}

// A valid-checksum state with one impossible value, from a driver that is broken.
struct BadState {
  std::string name;
  StatePacket packet;
  std::string expected;  // the problem named in the run's message
};

StatePacket home_state() {
  StatePacket p;
  p.sequence = 1'000'000;  // newer than anything the in-process driver sends in a test
  p.joint_angle = ArmDriverOptions{}.initial_joints;
  return p;
}

std::vector<BadState> bad_states() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<BadState> v;
  const auto with = [&](std::string name, auto change, std::string expected) {
    StatePacket p = home_state();
    change(p);
    v.push_back({std::move(name), p, std::move(expected)});
  };
  with(
      "huge_joint", [](StatePacket& p) { p.joint_angle[0] = 1e300; }, "joint-out-of-range: j1");
  // j2's limit is 50° = 0.8727 rad; 45° is past it by more than the 1° tolerance.
  with(
      "q2_below_limit", [](StatePacket& p) { p.joint_angle[1] = models::deg_to_rad(45); },
      "joint-out-of-range: j2");
  with(
      "q3_above_limit", [](StatePacket& p) { p.joint_angle[2] = models::deg_to_rad(330); },
      "joint-out-of-range: j3");
  with(
      "minus_50_rad", [](StatePacket& p) { p.joint_angle[4] = -50.0; }, "joint-out-of-range: j5");
  with(
      "gripper_5", [](StatePacket& p) { p.gripper = 5.0; }, "gripper-out-of-range");
  with(
      "gripper_minus_3", [](StatePacket& p) { p.gripper = -3.0; }, "gripper-out-of-range");
  with(
      "joint_speed", [](StatePacket& p) { p.joint_velocity[3] = 10.0; }, "joint-speed: j4");
  with(
      "nan_joint", [=](StatePacket& p) { p.joint_angle[1] = nan; }, "non-finite");
  with(
      "inf_gripper", [=](StatePacket& p) { p.gripper = inf; }, "non-finite");
  with(
      "inf_velocity", [=](StatePacket& p) { p.joint_velocity[0] = -inf; }, "non-finite");
  with(
      "unknown_status_bit", [](StatePacket& p) { p.status = 1U << 9; }, "unknown-status");
  return v;
}

// Test names and messages show the class, not the packet's bytes.
void PrintTo(const BadState& bad, std::ostream* os) { *os << bad.name; }

class HilBadState : public ::testing::TestWithParam<BadState> {};

TEST_P(HilBadState, EndsTheRunWithStopsBeforeTheControllerSeesIt) {
  const BadState& bad = GetParam();
  SafetyRig rig;
  bool saw_bad = false;
  const HilResult r = rig.run(1000, [&](const HilTickInput& in) {
    if (in.state->sequence == bad.packet.sequence) saw_bad = true;
    if (in.tick == 30) rig.link.inject(encode_state(bad.packet));
    return moving_command();
  });
  EXPECT_EQ(r.stop, HilStop::kBadState) << r.status_text();
  EXPECT_FALSE(saw_bad) << "an impossible state reached the controller";
  EXPECT_EQ(r.kernel_ticks, 31) << "the run ends at the next tick's poll";
  EXPECT_NE(r.message.find(bad.expected), std::string::npos) << r.message;
  EXPECT_NE(r.status_text().find("bad-state"), std::string::npos);
  expect_stopped(rig);
}

INSTANTIATE_TEST_SUITE_P(EveryClass, HilBadState, ::testing::ValuesIn(bad_states()),
                         [](const auto& info) { return info.param.name; });

TEST(StateCheck, PossibleStatesPassAndTheLimitsComeFromTheModel) {
  const StateRanges ranges;
  StatePacket p = home_state();
  EXPECT_TRUE(check_state(p, ranges).ok());
  // At a limit, and within the 1° tolerance past it, a sensor reading is possible.
  p.joint_angle[1] = ranges.limits.j2_min;
  EXPECT_TRUE(check_state(p, ranges).ok());
  p.joint_angle[1] = ranges.limits.j2_min - models::deg_to_rad(0.9);
  EXPECT_TRUE(check_state(p, ranges).ok());
  p.joint_angle[1] = ranges.limits.j2_min - models::deg_to_rad(1.1);
  const StateVerdict v = check_state(p, ranges);
  EXPECT_EQ(v.problem, StateProblem::kJointOutOfRange);
  EXPECT_EQ(v.joint, 1);
  EXPECT_NE(v.describe(ranges).find("limits [0.872665, 5.41052] rad"), std::string::npos)
      << v.describe(ranges);
  // A continuous joint one turn past 2π is possible (unwrapped), three turns are not.
  p = home_state();
  p.joint_angle[0] = 2.0 * std::numbers::pi + 1.0;
  EXPECT_TRUE(check_state(p, ranges).ok());
  p.joint_angle[0] = 6.0 * std::numbers::pi;
  EXPECT_EQ(check_state(p, ranges).problem, StateProblem::kJointOutOfRange);
  // Fully closed and a hair past it read fine; speeds up to 1.5× the limit too.
  p = home_state();
  p.gripper = 1.04;
  p.joint_velocity[0] = 1.4 * ranges.limits.max_speed[0];
  EXPECT_TRUE(check_state(p, ranges).ok());
}

}  // namespace
}  // namespace telos::hardware
