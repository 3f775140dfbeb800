#include "telos/hardware/ros/joy_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "telos/core/input_error.hpp"

namespace telos::hardware::ros {
namespace {

std::string message_of(const std::string& text) {
  try {
    (void)JoyMapping::parse(text, "joy.map");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string source_dir() {
  const char* s = std::getenv("TELOS_SOURCE_DIR");
  return s != nullptr ? s : ".";
}

TEST(JoyMapping, ParsesAJoystick) {
  const JoyMapping m = JoyMapping::parse(
      "# pad\ndevice joystick\naxis x 1\naxis y 0 invert\naxis twist 3 -1 1 center 0.2\n"
      "button mode 4\ntimeout 0.5\n",
      "joy.map");
  EXPECT_EQ(m.kind, InputDeviceKind::kJoystick);
  EXPECT_EQ(m.x->index, 1);
  EXPECT_TRUE(m.y->invert);
  EXPECT_DOUBLE_EQ(m.twist->center, 0.2);
  EXPECT_EQ(*m.mode_button, 4);
  EXPECT_EQ(m.max_axis_index(), 3);
  EXPECT_EQ(m.max_button_index(), 4);
  EXPECT_DOUBLE_EQ(m.timeout_s, 0.5);
}

TEST(JoyMapping, NormalizesEachSideOfTheCentre) {
  // Range [0, 1] with centre 0.25: 0 → −1, 0.25 → 0, 0.625 → (0.625 − 0.25) / 0.75 = 0.5, 1 → 1,
  // beyond clamps; invert flips.
  JoyAxis a{.index = 0, .min = 0.0, .max = 1.0, .center = 0.25, .invert = false};
  EXPECT_DOUBLE_EQ(a.normalize(0.0), -1.0);
  EXPECT_DOUBLE_EQ(a.normalize(0.25), 0.0);
  EXPECT_DOUBLE_EQ(a.normalize(0.625), 0.5);
  EXPECT_DOUBLE_EQ(a.normalize(2.0), 1.0);
  EXPECT_DOUBLE_EQ(a.normalize(0.125), -0.5);  // (0.125 − 0.25) / 0.25
  a.invert = true;
  EXPECT_DOUBLE_EQ(a.normalize(0.625), -0.5);
  EXPECT_DOUBLE_EQ(a.normalize(std::nan("")), 0.0);
}

TEST(JoyMapping, MapsAMessageAndRejectsAShortOne) {
  const JoyMapping m = JoyMapping::parse(
      "device joystick\naxis x 1\naxis y 0 invert\naxis twist 3\nbutton mode 0\n", "joy.map");
  const std::vector<float> axes = {0.5F, -1.0F, 0.0F, 0.25F};
  const std::vector<std::int32_t> buttons = {1, 0};
  const auto s = m.map(axes, buttons);
  ASSERT_TRUE(s);
  EXPECT_DOUBLE_EQ(s->x, -1.0);
  EXPECT_DOUBLE_EQ(s->y, -0.5);
  EXPECT_DOUBLE_EQ(s->twist, 0.25);
  EXPECT_TRUE(s->mode_button);
  const std::vector<float> few = {0.5F, 0.0F};
  EXPECT_FALSE(m.map(few, buttons));
  EXPECT_FALSE(m.map(axes, std::vector<std::int32_t>{}));
}

TEST(JoyMapping, ErrorsNameLineColumnAndWhatWasExpected) {
  EXPECT_EQ(message_of("device joystick\naxis q 1\n"),
            "joy.map:2:6: expected axis x, y, twist or pressure, got 'q'");
  EXPECT_EQ(message_of("device joystick\naxis x ABS_X\n"),
            "joy.map:2:8: expected an axis index 0..255, got 'ABS_X'");
  EXPECT_EQ(message_of("device sip-n-puff\naxis pressure 0 1 -1\n"),
            "joy.map:2:19: expected MAX greater than MIN");
  EXPECT_EQ(message_of("device joystick\naxis x 0\naxis y 1\naxis twist 2\n"),
            "joy.map:5: a joystick needs axis x, axis y, axis twist and button mode");
  EXPECT_EQ(message_of("axis x 0\n"),
            "joy.map:2: missing 'device joystick' or 'device sip-n-puff'");
  EXPECT_EQ(message_of("device sip-n-puff\naxis pressure 0 center 3\n"),
            "joy.map:2:24: expected the centre strictly between MIN and MAX");
}

TEST(JoyMapping, ShippedMappingFilesParse) {
  const std::string dir = source_dir() + "/hardware/ros/mappings/";
  EXPECT_EQ(JoyMapping::load(dir + "gamepad.joy").kind, InputDeviceKind::kJoystick);
  EXPECT_EQ(JoyMapping::load(dir + "kinova-joystick.joy").kind, InputDeviceKind::kJoystick);
  const JoyMapping snp = JoyMapping::load(dir + "sip-n-puff.joy");
  EXPECT_EQ(snp.kind, InputDeviceKind::kSipAndPuff);
  EXPECT_EQ(snp.pressure->index, 0);
  EXPECT_THROW((void)JoyMapping::load(dir + "missing.joy"), InputError);
}

}  // namespace
}  // namespace telos::hardware::ros
