// The Sip-N-Puff (docs/operator.md): |p| < 0.002 nothing, [0.002, 0.3) soft, [0.3, 0.5) dead band,
// [0.5, 1] hard; soft moves, hard switches and locks until the signal returns to nothing.
#include "telos/models/operator/sip_n_puff_interface.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

DeviceSignal pressure(double p) {
  DeviceSignal s;
  s.pressure = p;
  return s;
}

TEST(SipNPuffInterface, ClassifiesTheSpecThresholds) {
  const SipNPuffOptions o;
  EXPECT_EQ(o.classify(0.0), PressureLevel::kNothing);
  EXPECT_EQ(o.classify(0.0019), PressureLevel::kNothing);
  EXPECT_EQ(o.classify(0.002), PressureLevel::kSoft);
  EXPECT_EQ(o.classify(-0.29), PressureLevel::kSoft);
  EXPECT_EQ(o.classify(0.3), PressureLevel::kDeadBand);
  EXPECT_EQ(o.classify(-0.49), PressureLevel::kDeadBand);
  EXPECT_EQ(o.classify(0.5), PressureLevel::kHard);
  EXPECT_EQ(o.classify(-1.0), PressureLevel::kHard);
}

TEST(SipNPuffInterface, SoftPuffAndSipMoveTheActiveAxisAtFullSpeed) {
  const SipNPuffInterface snp;
  InterfaceState st = snp.initial_state();
  auto out = snp.step(pressure(0.01), 0, &st);  // forward-back, puff → +vx
  EXPECT_EQ(out.mode, ControlMode::kForwardBack);
  EXPECT_EQ(out.twist[0], 0.15);
  out = snp.step(pressure(-0.29), 1, &st);  // sip → −vx, whatever the soft strength
  EXPECT_EQ(out.twist[0], -0.15);
  out = snp.step(pressure(0.4), 2, &st);  // dead band: nothing, no switch
  EXPECT_EQ(out.twist, Twist::Zero());
  EXPECT_FALSE(out.mode_switched);
  out = snp.step(pressure(0.001), 3, &st);
  EXPECT_EQ(out.twist, Twist::Zero());
}

TEST(SipNPuffInterface, HardPuffSwitchesNextAndLocksUntilNothing) {
  const SipNPuffInterface snp;
  InterfaceState st = snp.initial_state();
  auto out = snp.step(pressure(0.8), 0, &st);
  EXPECT_TRUE(out.mode_switched);
  EXPECT_EQ(out.mode, ControlMode::kLeftRight);
  EXPECT_TRUE(st.locked);
  // Still hard, then soft on the way down: locked, so no second switch and no motion.
  out = snp.step(pressure(0.9), 1, &st);
  EXPECT_FALSE(out.mode_switched);
  out = snp.step(pressure(0.1), 2, &st);
  EXPECT_EQ(out.twist, Twist::Zero());
  EXPECT_EQ(out.mode, ControlMode::kLeftRight);
  out = snp.step(pressure(0.0), 3, &st);  // released: unlocked
  EXPECT_FALSE(st.locked);
  out = snp.step(pressure(-0.1), 4, &st);  // soft sip → −vy
  EXPECT_EQ(out.twist[1], -0.15);
  EXPECT_EQ(st.mode_switches, 1);
}

TEST(SipNPuffInterface, HardSipSwitchesToThePreviousModeWrappingAround) {
  const SipNPuffInterface snp;
  InterfaceState st = snp.initial_state();
  auto out = snp.step(pressure(-0.6), 0, &st);  // previous of forward-back is finger
  EXPECT_EQ(out.mode, ControlMode::kFinger);
  (void)snp.step(pressure(0.0), 1, &st);
  out = snp.step(pressure(0.2), 2, &st);  // finger: a soft puff closes at 1 /s
  EXPECT_EQ(out.gripper_rate, 1.0);
  EXPECT_EQ(out.twist, Twist::Zero());
  (void)snp.step(pressure(-0.55), 3, &st);  // previous: wrist-orientation
  (void)snp.step(pressure(0.0), 4, &st);
  out = snp.step(pressure(0.2), 5, &st);
  EXPECT_EQ(out.mode, ControlMode::kWristOrientation);
  EXPECT_EQ(out.twist[5], 0.5);
  EXPECT_EQ(st.mode_switches, 2);
}

TEST(SipNPuffInterface, SwitchPlanGoesTheShorterWayRound) {
  const SipNPuffInterface snp;
  // forward-back (0) → up-down (2): 2 forward; → finger (6): 1 back; → lateral (3): 3 forward
  // (4 back); up-down (2) → finger (6): 4 forward or 3 back → 3 back.
  auto plan = snp.switch_plan(ControlMode::kForwardBack, ControlMode::kUpDown);
  EXPECT_EQ(plan.presses, 2);
  EXPECT_EQ(plan.direction, 1);
  plan = snp.switch_plan(ControlMode::kForwardBack, ControlMode::kFinger);
  EXPECT_EQ(plan.presses, 1);
  EXPECT_EQ(plan.direction, -1);
  plan = snp.switch_plan(ControlMode::kForwardBack, ControlMode::kLateralOrientation);
  EXPECT_EQ(plan.presses, 3);
  EXPECT_EQ(plan.direction, 1);
  plan = snp.switch_plan(ControlMode::kUpDown, ControlMode::kFinger);
  EXPECT_EQ(plan.presses, 3);
  EXPECT_EQ(plan.direction, -1);
}

TEST(SipNPuffInterface, NominalLevelsSitInTheirBands) {
  const SipNPuffInterface snp;
  const SipNPuffOptions& o = snp.options();
  EXPECT_EQ(o.classify(snp.soft_level()), PressureLevel::kSoft);
  EXPECT_EQ(o.classify(snp.hard_level()), PressureLevel::kHard);
  SmallVec c(1);
  c[0] = -0.3;
  EXPECT_EQ(snp.move_signal(ControlMode::kUpDown, c).pressure, -snp.soft_level());
  EXPECT_EQ(snp.switch_signal(-1).pressure, -snp.hard_level());
}

TEST(SipNPuffInterface, RejectsBadPressureNamingDeviceAndTick) {
  const SipNPuffInterface snp;
  InterfaceState st = snp.initial_state();
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity(), -1.5}) {
    EXPECT_THAT([&] { (void)snp.step(pressure(bad), 7, &st); },
                ::testing::ThrowsMessage<InputError>(::testing::AllOf(
                    ::testing::HasSubstr("sip-n-puff: tick 7"), ::testing::HasSubstr("pressure"))));
  }
}

TEST(SipNPuffInterface, RejectsUnorderedThresholds) {
  SipNPuffOptions o;
  o.dead_band_threshold = 0.6;  // above the hard threshold
  EXPECT_THAT(
      [&] { SipNPuffInterface s(o); },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("interface.hard_threshold")));
}

}  // namespace
}  // namespace telos::models
