// The evdev reader fed real `struct input_event` records: through a pipe always, through a uinput
// device where the kernel allows it.
#include "telos/hardware/evdev_input.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/input.h>
#include <linux/uinput.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

constexpr const char* kJoystickMap = R"(# a 3-axis joystick with a trigger
device joystick
axis x      ABS_X  -32768 32767
axis y      ABS_Y  -32768 32767 invert
axis twist  ABS_RZ 0 255 center 128
button mode BTN_TRIGGER
)";

constexpr const char* kSipMap = R"(device sip-n-puff
axis pressure ABS_Z 0 1023 center 511   # 10-bit sensor, neutral at 511
)";

struct Pipe {
  Pipe() { EXPECT_EQ(::pipe(fds), 0); }
  ~Pipe() {
    if (fds[1] >= 0) ::close(fds[1]);
  }
  void write_event(std::uint16_t type, std::uint16_t code, std::int32_t value) const {
    input_event e{};
    e.type = type;
    e.code = code;
    e.value = value;
    ASSERT_EQ(::write(fds[1], &e, sizeof e), static_cast<ssize_t>(sizeof e));
  }
  void write_bytes(const void* p, std::size_t n) const {
    ASSERT_EQ(::write(fds[1], p, n), static_cast<ssize_t>(n));
  }
  void sync() const { write_event(EV_SYN, SYN_REPORT, 0); }
  void close_writer() {
    ::close(fds[1]);
    fds[1] = -1;
  }
  int fds[2] = {-1, -1};
};

TEST(EvdevMapping, ParsesTheDocumentedExample) {
  const EvdevMapping m = EvdevMapping::parse(kJoystickMap, "joy.map");
  EXPECT_EQ(m.kind, InputDeviceKind::kJoystick);
  EXPECT_EQ(m.x->code, ABS_X);
  EXPECT_TRUE(m.y->invert);
  EXPECT_EQ(m.twist->code, ABS_RZ);
  EXPECT_DOUBLE_EQ(m.twist->center, 128.0);
  EXPECT_EQ(*m.mode_button, BTN_TRIGGER);
  // ABS_X −32768..32767 has its centre at −0.5: 32767 → +1, −32768 → −1, −0.5 → 0.
  EXPECT_DOUBLE_EQ(m.x->normalize(32767), 1.0);
  EXPECT_DOUBLE_EQ(m.x->normalize(-32768), -1.0);
  // twist 0..255 centred at 128: 192 → (192 − 128) / 127 = 0.50394, 64 → −64 / 128 = −0.5.
  EXPECT_NEAR(m.twist->normalize(192), 64.0 / 127.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.twist->normalize(64), -0.5);
  EXPECT_DOUBLE_EQ(m.twist->normalize(9999), 1.0) << "clamped";
}

void expect_error(const char* text, const std::string& where_what) {
  try {
    (void)EvdevMapping::parse(text, "m.map");
    ADD_FAILURE() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where_what), std::string::npos) << e.what();
  }
}

TEST(EvdevMapping, ErrorsSayWhereAndWhat) {
  expect_error("device joystick\naxis q ABS_X 0 1\n", "m.map:2:6");
  expect_error("device joystick\naxis x ABS_X 0 1\n", "a joystick needs");
  expect_error("device sip-n-puff\naxis pressure ABS_NOPE 0 1\n", "unknown event code 'ABS_NOPE'");
  expect_error("device sip-n-puff\naxis pressure ABS_X 5 5\n", "expected max > min");
  expect_error("device sip-n-puff\naxis pressure ABS_X 0 10 center 10\n", "min < center < max");
  expect_error("device sip-n-puff\naxis pressure ABS_X 0 ten\n", "m.map:2:23");
  expect_error("device robot\n", "expected 'joystick' or 'sip-n-puff'");
  expect_error("axis pressure ABS_X 0 1\n", "missing 'device");
  expect_error("device sip-n-puff\naxis pressure BTN_A 0 1\n", "expected a ABS_* code");
  EXPECT_THROW((void)EvdevMapping::load("/nonexistent/telos.map"), InputError);
}

TEST(EvdevMapping, AcceptsNumericCodes) {
  const EvdevMapping m = EvdevMapping::parse("device sip-n-puff\naxis pressure 0x02 0 100", "m");
  EXPECT_EQ(m.pressure->code, ABS_Z);
}

TEST(EvdevInput, JoystickFramesBecomeSignalsAtSynReport) {
  Pipe pipe;
  EvdevInput in(pipe.fds[0], EvdevMapping::parse(kJoystickMap, "joy"), "pipe");
  EXPECT_EQ(in.poll().x, 0.0) << "neutral before any event";
  pipe.write_event(EV_ABS, ABS_X, 32767);
  pipe.write_event(EV_ABS, ABS_Y, 16383);  // (16383 + 0.5) / 32767.5 = 0.4999924, inverted
  EXPECT_EQ(in.poll().x, 0.0) << "nothing counts before SYN_REPORT";
  pipe.write_event(EV_ABS, ABS_RZ, 0);
  pipe.write_event(EV_KEY, BTN_TRIGGER, 1);
  pipe.sync();
  const InputSample s = in.poll();
  EXPECT_DOUBLE_EQ(s.x, 1.0);
  EXPECT_NEAR(s.y, -16383.5 / 32767.5, 1e-12);
  EXPECT_DOUBLE_EQ(s.twist, -1.0);
  EXPECT_TRUE(s.mode_button);
  EXPECT_EQ(s.mode_presses, 1);
  EXPECT_TRUE(s.connected);
  // Release and press twice within one poll: two presses counted, button held.
  pipe.write_event(EV_KEY, BTN_TRIGGER, 0);
  pipe.sync();
  pipe.write_event(EV_KEY, BTN_TRIGGER, 1);
  pipe.write_event(EV_KEY, BTN_TRIGGER, 2);  // auto-repeat is no press
  pipe.sync();
  pipe.write_event(EV_KEY, BTN_TRIGGER, 0);
  pipe.sync();
  pipe.write_event(EV_KEY, BTN_TRIGGER, 1);
  pipe.sync();
  EXPECT_EQ(in.poll().mode_presses, 2);
  EXPECT_EQ(in.poll().mode_presses, 0) << "counted once";
  EXPECT_EQ(in.frames(), 5U);
}

TEST(EvdevInput, SipAndPuffPressure) {
  Pipe pipe;
  EvdevInput in(pipe.fds[0], EvdevMapping::parse(kSipMap, "sip"), "pipe");
  // 1023 → +1 (hard puff); 255.5 → (255.5 − 511) / 511 = −0.5 (sip); 511 → 0.
  pipe.write_event(EV_ABS, ABS_Z, 1023);
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().pressure, 1.0);
  pipe.write_event(EV_ABS, ABS_Z, 0);
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().pressure, -1.0);
  pipe.write_event(EV_ABS, ABS_Z, 511);
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().pressure, 0.0);
}

TEST(EvdevInput, EventsSplitAcrossReadsAreReassembled) {
  Pipe pipe;
  EvdevInput in(pipe.fds[0], EvdevMapping::parse(kSipMap, "sip"), "pipe");
  input_event e[2]{};
  e[0].type = EV_ABS;
  e[0].code = ABS_Z;
  e[0].value = 1023;
  e[1].type = EV_SYN;
  e[1].code = SYN_REPORT;
  const auto* bytes = reinterpret_cast<const std::uint8_t*>(e);
  pipe.write_bytes(bytes, 10);  // part of the first event
  EXPECT_EQ(in.poll().pressure, 0.0);
  pipe.write_bytes(bytes + 10, sizeof e - 10);
  EXPECT_DOUBLE_EQ(in.poll().pressure, 1.0);
}

TEST(EvdevInput, DroppedFrameIsDiscardedUntilTheNextReport) {
  Pipe pipe;
  EvdevInput in(pipe.fds[0], EvdevMapping::parse(kSipMap, "sip"), "pipe");
  pipe.write_event(EV_ABS, ABS_Z, 767);  // (767 − 511) / 512 = 0.5
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().pressure, 0.5);
  pipe.write_event(EV_SYN, SYN_DROPPED, 0);
  pipe.write_event(EV_ABS, ABS_Z, 1023);  // part of a broken frame: ignored
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().pressure, 0.5) << "a pipe cannot be re-read: the last state stands";
  EXPECT_EQ(in.dropped_frames(), 1U);
}

TEST(EvdevInput, UnpluggedReadsNeutralAndRecordsTheFault) {
  Pipe pipe;
  EvdevInput in(pipe.fds[0], EvdevMapping::parse(kJoystickMap, "joy"), "pipe");
  pipe.write_event(EV_ABS, ABS_X, 32767);
  pipe.write_event(EV_KEY, BTN_TRIGGER, 1);
  pipe.sync();
  EXPECT_DOUBLE_EQ(in.poll().x, 1.0);
  pipe.close_writer();  // the device goes away mid-run
  const InputSample s = in.poll();
  EXPECT_FALSE(s.connected);
  EXPECT_EQ(s.x, 0.0);
  EXPECT_FALSE(s.mode_button);
  EXPECT_EQ(in.fault(), InputFault::kEndOfFile);
  EXPECT_EQ(in.fault_message(), "pipe: end-of-file");
  EXPECT_FALSE(in.poll().connected) << "stays neutral";
}

TEST(EvdevInput, OpeningAMissingDeviceIsAnInputError) {
  EXPECT_THROW(
      (void)EvdevInput::open("/dev/input/event-telos-none", EvdevMapping::parse(kSipMap, "sip")),
      InputError);
}

TEST(EvdevInput, ThroughUinput) {
  const int ui = ::open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (ui < 0) {
    GTEST_SKIP() << "/dev/uinput is not writable here (" << std::strerror(errno)
                 << "); the pipe tests feed the same input_event records";
  }
  // A virtual joystick with ABS_X and BTN_TRIGGER.
  ::ioctl(ui, UI_SET_EVBIT, EV_KEY);
  ::ioctl(ui, UI_SET_KEYBIT, BTN_TRIGGER);
  ::ioctl(ui, UI_SET_EVBIT, EV_ABS);
  ::ioctl(ui, UI_SET_ABSBIT, ABS_X);
  uinput_user_dev dev{};
  std::snprintf(dev.name, sizeof dev.name, "telos-test-joystick");
  dev.id.bustype = BUS_VIRTUAL;
  dev.absmin[ABS_X] = -100;
  dev.absmax[ABS_X] = 100;
  ASSERT_EQ(::write(ui, &dev, sizeof dev), static_cast<ssize_t>(sizeof dev));
  ASSERT_EQ(::ioctl(ui, UI_DEV_CREATE), 0);
  char sys[64] = {};
  std::string node;
  if (::ioctl(ui, UI_GET_SYSNAME(sizeof sys), sys) >= 0) {
    for (int i = 0; i < 32 && node.empty(); ++i) {
      const std::string candidate =
          "/sys/devices/virtual/input/" + std::string(sys) + "/event" + std::to_string(i);
      if (::access(candidate.c_str(), F_OK) == 0) node = "/dev/input/event" + std::to_string(i);
    }
  }
  if (node.empty()) {
    ::ioctl(ui, UI_DEV_DESTROY);
    ::close(ui);
    GTEST_SKIP() << "uinput device created but its /dev/input node was not found";
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // udev creates the node
  EvdevInput in = EvdevInput::open(
      node, EvdevMapping::parse("device sip-n-puff\naxis pressure ABS_X -100 100", "u"));
  input_event e[2]{};
  e[0].type = EV_ABS;
  e[0].code = ABS_X;
  e[0].value = 50;
  e[1].type = EV_SYN;
  e[1].code = SYN_REPORT;
  ASSERT_EQ(::write(ui, e, sizeof e), static_cast<ssize_t>(sizeof e));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_DOUBLE_EQ(in.poll().pressure, 0.5);
  ::ioctl(ui, UI_DEV_DESTROY);  // unplug
  ::close(ui);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(in.poll().connected);
  EXPECT_EQ(in.fault(), InputFault::kDeviceGone);
}

}  // namespace
}  // namespace telos::hardware
