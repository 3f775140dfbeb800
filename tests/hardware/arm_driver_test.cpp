#include "telos/hardware/arm_driver.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

namespace telos::hardware {
namespace {

CommandBytes joint_command(std::uint32_t seq, std::array<double, 6> v, std::uint16_t flags = 0) {
  CommandPacket p;
  p.sequence = seq;
  p.tick = seq;
  p.velocity = v;
  p.flags = flags;
  return encode_command(p);
}

// The driver parks the arm where a scenario starts by default: the one home pose of the models
// (docs/robot.md: q = (4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233)), and its state packet
// reports it.
TEST(ArmDriver, StartsAtTheKinovaHomePose) {
  ArmDriver d({});
  const JointArray home = {4.80469, 2.92482, 1.002, 4.20319, 1.4458, 1.3233};
  EXPECT_EQ(d.joints(), home);
  EXPECT_EQ(d.joints(), models::kHomePose);
  EXPECT_EQ(d.make_state().joint_angle, home);
}

TEST(ArmDriver, IntegratesJointVelocityOverDt) {
  ArmDriver d({});
  const double q1 = d.joints()[0];
  // 0.1 rad/s on j1 for 100 ticks of 10 ms: +0.1 rad.
  for (std::uint32_t i = 1; i <= 100; ++i) {
    d.receive(joint_command(i, {0.1, 0, 0, 0, 0, 0}));
    d.step();
  }
  EXPECT_NEAR(d.joints()[0] - q1, 0.1, 1e-12);
  EXPECT_EQ(d.counters().applied, 100U);
  EXPECT_EQ(d.counters().watchdog_trips, 0U);
}

TEST(ArmDriver, WatchdogHoldsOneTickThenStops) {
  ArmDriver d({});  // watchdog 2 ticks
  d.receive(joint_command(1, {0.1, 0, 0, 0, 0, 0}));
  d.step();  // fresh: moves
  EXPECT_DOUBLE_EQ(d.applied_velocity()[0], 0.1);
  d.step();  // 1 tick without a command: the command is held (the arm's one-tick hold)
  EXPECT_DOUBLE_EQ(d.applied_velocity()[0], 0.1);
  EXPECT_FALSE(d.watchdog_active());
  d.step();  // 2 ticks: stopped
  EXPECT_EQ(d.applied_velocity()[0], 0.0);
  EXPECT_TRUE(d.watchdog_active());
  EXPECT_EQ(d.counters().watchdog_trips, 1U);
  EXPECT_EQ(d.counters().max_stale_motion_ticks, 1);
  d.receive(joint_command(2, {0.2, 0, 0, 0, 0, 0}));
  d.step();  // recovers with the next valid command
  EXPECT_DOUBLE_EQ(d.applied_velocity()[0], 0.2);
  EXPECT_EQ(d.make_state().status & driver_status::kWatchdog, 0);
}

TEST(ArmDriver, AppliesOnlyTheNewestOfABurstAndDropsStaleOnes) {
  ArmDriver d({});
  d.receive(joint_command(5, {0.1, 0, 0, 0, 0, 0}));
  d.receive(joint_command(6, {0.2, 0, 0, 0, 0, 0}));
  d.receive(joint_command(6, {0.2, 0, 0, 0, 0, 0}));  // duplicate
  d.receive(joint_command(4, {0.5, 0, 0, 0, 0, 0}));  // out of order: never acted on
  d.step();
  EXPECT_DOUBLE_EQ(d.applied_velocity()[0], 0.2);
  EXPECT_EQ(d.counters().superseded, 1U);
  EXPECT_EQ(d.counters().commands.duplicates, 1U);
  EXPECT_EQ(d.counters().commands.out_of_order, 1U);
  CommandBytes bad = joint_command(7, {0.3, 0, 0, 0, 0, 0});
  bad[30] ^= 0x40;
  EXPECT_EQ(d.receive(bad), Receipt::kMalformed);
  d.step();
  EXPECT_DOUBLE_EQ(d.applied_velocity()[0], 0.2) << "held; the corrupted one is ignored";
}

TEST(ArmDriver, StopCommandHoldsZero) {
  ArmDriver d({});
  d.receive(joint_command(1, {0.1, 0, 0, 0, 0, 0}));
  d.step();
  d.receive(joint_command(2, {0.1, 0, 0, 0, 0, 0}, command_flags::kStop));
  d.step();
  EXPECT_EQ(d.applied_velocity()[0], 0.0);
  EXPECT_NE(d.status() & driver_status::kStopped, 0);
  EXPECT_EQ(d.counters().stop_commands, 1U);
  EXPECT_EQ(d.counters().watchdog_trips, 0U);
}

TEST(ArmDriver, ClampsTooFastCommandsAndStopsAtJointLimits) {
  ArmDriverOptions o;
  o.initial_joints = {0, 50.5 * kDegree, 1.0, 0, 0, 0};  // j2 half a degree above its 50° limit
  ArmDriver d(o);
  // j2 at −2 rad/s is clamped to −36°/s; after 10 ms (−0.36°) it is at 50.14°, then at the limit.
  d.receive(joint_command(1, {0, -2.0, 0, 0, 0, 0}));
  d.step();
  EXPECT_NEAR(d.applied_velocity()[1], -36 * kDegree, 1e-12);
  EXPECT_NE(d.status() & driver_status::kClamped, 0);
  EXPECT_EQ(d.counters().clamped, 1U);
  d.receive(joint_command(2, {0, -2.0, 0, 0, 0, 0}));
  d.step();
  EXPECT_DOUBLE_EQ(d.joints()[1], 50 * kDegree);
  EXPECT_EQ(d.applied_velocity()[1], 0.0);
  EXPECT_NE(d.status() & driver_status::kJointLimit, 0);
}

TEST(ArmDriver, CartesianWithoutAResolverIsRefused) {
  ArmDriver d({});
  CommandPacket p;
  p.sequence = 1;
  p.mode = CommandMode::kCartesian;
  p.velocity = {0.1, 0, 0, 0, 0, 0};
  d.receive(encode_command(p));
  d.step();
  EXPECT_EQ(d.applied_velocity()[0], 0.0);
  EXPECT_NE(d.status() & driver_status::kUnsupported, 0);
}

TEST(ArmDriver, StateEchoesTheAppliedCommand) {
  ArmDriver d({});
  EXPECT_EQ(d.make_state().tick_echo, -1);
  d.receive(joint_command(9, {0, 0, 0, 0, 0, 0.3}));
  d.step();
  const StatePacket s = d.make_state();
  EXPECT_EQ(s.command_sequence, 9U);
  EXPECT_EQ(s.tick_echo, 9);
  EXPECT_EQ(s.sequence, 2U) << "each state takes a new sequence number";
  EXPECT_DOUBLE_EQ(s.joint_velocity[5], 0.3);
}

RC_GTEST_PROP(ArmDriverProperty, NeverMovesOnACommandOlderThanTheWatchdog, ()) {
  // Any pattern of arriving / missing commands: the arm moves at most W − 1 ticks past the last
  // command that arrived, and never faster than its limits.
  const int w = *rc::gen::inRange(1, 5);
  ArmDriverOptions o;
  o.watchdog_ticks = w;
  ArmDriver d(o);
  const auto arrivals = *rc::gen::container<std::vector<bool>>(rc::gen::arbitrary<bool>());
  std::uint32_t seq = 0;
  int since = 1000;
  for (const bool arrives : arrivals) {
    if (arrives) d.receive(joint_command(++seq, {3.0, -0.1, 0, 0, 0, 0.5}));
    d.step();
    since = arrives ? 0 : since + 1;
    const bool moving = d.applied_velocity()[0] != 0.0;
    if (since >= w) RC_ASSERT(!moving);
    RC_ASSERT(std::abs(d.applied_velocity()[0]) <= o.limits.max_speed[0]);
  }
  RC_ASSERT(d.counters().max_stale_motion_ticks <= w - 1);
}

}  // namespace
}  // namespace telos::hardware
