// The 3-axis joystick (docs/operator.md): dead zone 0.05, speeds 0.15 m/s and 0.5 rad/s, a button
// that cycles translation → wrist → finger on its rising edge.
#include "telos/models/operator/joystick_interface.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "telos/core/input_error.hpp"

namespace telos::models {
namespace {

DeviceSignal axes(double x, double y, double twist, bool button = false) {
  DeviceSignal s;
  s.axes = {x, y, twist};
  s.button = button;
  return s;
}

TEST(JoystickInterface, TranslationScalesPastTheDeadZone) {
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  // x = 0.525: (0.525 − 0.05) / 0.95 = 0.5 → vx = 0.5 · 0.15 = 0.075 m/s.
  // y = −1: −(1 − 0.05) / 0.95 = −1 → vy = −0.15. twist = 0.04 is inside the dead zone → 0.
  const auto out = joystick.step(axes(0.525, -1.0, 0.04), 0, &st);
  EXPECT_EQ(out.mode, ControlMode::kTranslation);
  EXPECT_NEAR(out.twist[0], 0.075, 1e-12);
  EXPECT_NEAR(out.twist[1], -0.15, 1e-12);
  EXPECT_EQ(out.twist[2], 0.0);
  EXPECT_EQ(out.twist.tail<3>(), Vec3::Zero());
  EXPECT_EQ(out.gripper_rate, 0.0);
  EXPECT_FALSE(out.mode_switched);
}

TEST(JoystickInterface, ButtonCyclesModesOnItsRisingEdgeOnly) {
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  // Press (wrist), hold (still wrist), release, press (finger), release, press (translation).
  const std::array<bool, 6> button = {true, true, false, true, false, true};
  const std::array<ControlMode, 6> expected = {ControlMode::kWrist,  ControlMode::kWrist,
                                               ControlMode::kWrist,  ControlMode::kFinger,
                                               ControlMode::kFinger, ControlMode::kTranslation};
  for (std::size_t i = 0; i < button.size(); ++i) {
    const auto out = joystick.step(axes(0, 0, 0, button[i]), static_cast<std::int64_t>(i), &st);
    EXPECT_EQ(out.mode, expected[i]) << i;
    EXPECT_EQ(out.mode_switched, i == 0 || i == 3 || i == 5) << i;
  }
  EXPECT_EQ(st.mode_switches, 3);
}

TEST(JoystickInterface, EveryPressADeviceCountedSwitchesEvenWithinOneTick) {
  // docs/hardware.md: no press between two ticks is lost. A device's count is the number of
  // switches whatever the level did: two presses between ticks 0 and 1 go from translation past
  // wrist to finger; a release and a press between two ticks with the button held at both (no
  // rising edge) still switch once; three presses come round to the mode they left, counted 3.
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  DeviceSignal s = axes(0, 0, 0, true);
  s.presses = 2;
  auto out = joystick.step(s, 1, &st);
  EXPECT_EQ(out.mode, ControlMode::kFinger);
  EXPECT_TRUE(out.mode_switched);
  EXPECT_EQ(st.mode_switches, 2);
  s.presses = 0;  // held: nothing more
  out = joystick.step(s, 2, &st);
  EXPECT_EQ(out.mode, ControlMode::kFinger);
  EXPECT_FALSE(out.mode_switched);
  s.presses = 1;  // released and pressed again between ticks 2 and 3, held at both
  out = joystick.step(s, 3, &st);
  EXPECT_EQ(out.mode, ControlMode::kTranslation);
  EXPECT_EQ(st.mode_switches, 3);
  s.presses = 3;
  out = joystick.step(s, 4, &st);
  EXPECT_EQ(out.mode, ControlMode::kTranslation);
  EXPECT_TRUE(out.mode_switched);
  EXPECT_EQ(st.mode_switches, 6);
  // A count of one at the rising edge is that one press, not two.
  InterfaceState fresh = joystick.initial_state();
  s.presses = 1;
  EXPECT_EQ(joystick.step(s, 0, &fresh).mode, ControlMode::kWrist);
  EXPECT_EQ(fresh.mode_switches, 1);
}

TEST(JoystickInterface, WristAndFingerModesMapTheSameAxes) {
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  auto out = joystick.step(axes(1.0, 0.0, -0.525, true), 0, &st);  // press: wrist at once
  EXPECT_EQ(out.mode, ControlMode::kWrist);
  EXPECT_EQ(out.twist.head<3>(), Vec3::Zero());
  EXPECT_NEAR(out.twist[3], 0.5, 1e-12);    // full deflection → 0.5 rad/s
  EXPECT_NEAR(out.twist[5], -0.25, 1e-12);  // −0.525 → −0.5 → −0.25 rad/s
  out = joystick.step(axes(0, 0, 0, false), 1, &st);
  out = joystick.step(axes(-0.525, 1.0, 1.0, true), 2, &st);  // finger: x only, − opens
  EXPECT_EQ(out.mode, ControlMode::kFinger);
  EXPECT_EQ(out.twist, Twist::Zero());
  EXPECT_NEAR(out.gripper_rate, -0.5, 1e-12);
}

TEST(JoystickInterface, MoveSignalIsReadBackExactly) {
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  SmallVec c(3);
  c << 0.3, -0.02, 0.9;
  const DeviceSignal s = joystick.move_signal(ControlMode::kTranslation, c);
  EXPECT_NEAR(s.axes[0], 0.05 + 0.95 * 0.3, 1e-15);
  const auto out = joystick.step(s, 0, &st);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.twist[i], 0.15 * c[i], 1e-15);
}

TEST(JoystickInterface, SwitchPlanCyclesForward) {
  const JoystickInterface joystick;
  EXPECT_EQ(joystick.switch_plan(ControlMode::kTranslation, ControlMode::kWrist).presses, 1);
  EXPECT_EQ(joystick.switch_plan(ControlMode::kWrist, ControlMode::kTranslation).presses, 2);
  EXPECT_EQ(joystick.switch_plan(ControlMode::kFinger, ControlMode::kFinger).presses, 0);
  EXPECT_EQ(joystick.switch_plan(ControlMode::kWrist, ControlMode::kTranslation).direction, 1);
}

TEST(JoystickInterface, RejectsNonFiniteAndOutOfRangeAxesNamingDeviceAndTick) {
  const JoystickInterface joystick;
  InterfaceState st = joystick.initial_state();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const DeviceSignal& bad : {axes(nan, 0, 0), axes(0, inf, 0), axes(0, 0, 1.0001)}) {
    try {
      (void)joystick.step(bad, 42, &st);
      ADD_FAILURE() << "accepted a bad signal";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), ::testing::HasSubstr("joystick"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("tick 42"));
      EXPECT_THAT(e.what(), ::testing::HasSubstr("[-1, 1]"));
      EXPECT_EQ(e.where().tick, 42);
    }
  }
  EXPECT_NO_THROW((void)joystick.step(axes(-1.0, 1.0, 0.0), 43, &st));
}

TEST(JoystickInterface, RejectsBadOptionsByKey) {
  JoystickOptions o;
  o.dead_zone = 1.0;
  EXPECT_THAT([&] { JoystickInterface j(o); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("interface.dead_zone")));
  o = {};
  o.speeds.max_linear = -0.1;
  EXPECT_THAT([&] { JoystickInterface j(o); },
              ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("interface.max_linear")));
}

}  // namespace
}  // namespace telos::models
