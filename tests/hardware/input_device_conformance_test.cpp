// The InputDevice conformance suite (input_device_conformance.hpp) on the devices this program
// can make: evdev through a pipe of real `struct input_event` records, evdev on a real kernel
// input device made with uinput (skipped, with the reason, where /dev/uinput cannot be used, as
// in most containers), and a recorded device log written to a file. The ROS /joy input runs the
// same suite in tests/hardware/ros/ros_joy_conformance_test.cpp.
#include "hardware/input_device_conformance.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/input.h>
#include <linux/uinput.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/hardware/evdev_input.hpp"
#include "telos/hardware/evdev_mapping.hpp"
#include "telos/hardware/input_device.hpp"
#include "telos/hardware/recorded_input.hpp"

namespace telos::hardware {
namespace {

// The mapping every evdev backend uses: a joystick, axes in thousandths, the trigger as mode.
EvdevMapping conformance_mapping() {
  return EvdevMapping::parse(
      "device joystick\naxis x ABS_X -1000 1000\naxis y ABS_Y -1000 1000\n"
      "axis twist ABS_RZ -1000 1000\nbutton mode BTN_TRIGGER\n",
      "conformance.map");
}

// One frame of `s` as the conformance mapping reads it (axes in thousandths), written to `fd`.
void write_frame(int fd, const InputSample& s) {
  const auto event = [fd](std::uint16_t type, std::uint16_t code, std::int32_t value) {
    input_event e{};
    e.type = type;
    e.code = code;
    e.value = value;
    ASSERT_EQ(::write(fd, &e, sizeof e), static_cast<ssize_t>(sizeof e));
  };
  event(EV_ABS, ABS_X, static_cast<std::int32_t>(s.x * 1000));
  event(EV_ABS, ABS_Y, static_cast<std::int32_t>(s.y * 1000));
  event(EV_ABS, ABS_RZ, static_cast<std::int32_t>(s.twist * 1000));
  event(EV_KEY, BTN_TRIGGER, s.mode_button ? 1 : 0);
  event(EV_SYN, SYN_REPORT, 0);
}

class EvdevPipeBackend final : public DeviceBackend {
 public:
  EvdevPipeBackend() {
    EXPECT_EQ(::pipe(fds_), 0);
    const EvdevMapping m = conformance_mapping();
    input_ = std::make_unique<EvdevInput>(fds_[0], m, "pipe");
  }
  ~EvdevPipeBackend() override {
    if (fds_[1] >= 0) ::close(fds_[1]);
  }
  InputDevice& device() override { return *input_; }
  void deliver(const InputSample& s) override { write_frame(fds_[1], s); }
  void disconnect() override {
    ::close(fds_[1]);
    fds_[1] = -1;
  }

 private:
  int fds_[2] = {-1, -1};
  std::unique_ptr<EvdevInput> input_;
};

// A real kernel input device: events written to /dev/uinput come out of /dev/input/eventN, which
// EvdevInput opens as it would a joystick; destroying the device unplugs it (ENODEV).
class EvdevUinputBackend final : public DeviceBackend {
 public:
  EvdevUinputBackend() {
    ufd_ = ::open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (ufd_ < 0) {
      unavailable_ = std::string("cannot open /dev/uinput: ") + std::strerror(errno);
      return;
    }
    bool ok = ::ioctl(ufd_, UI_SET_EVBIT, EV_KEY) == 0 &&
              ::ioctl(ufd_, UI_SET_KEYBIT, BTN_TRIGGER) == 0 &&
              ::ioctl(ufd_, UI_SET_EVBIT, EV_ABS) == 0;
    for (const int code : {ABS_X, ABS_Y, ABS_RZ}) {
      uinput_abs_setup abs{};
      abs.code = static_cast<std::uint16_t>(code);
      abs.absinfo.minimum = -1000;
      abs.absinfo.maximum = 1000;
      ok = ok && ::ioctl(ufd_, UI_SET_ABSBIT, code) == 0 && ::ioctl(ufd_, UI_ABS_SETUP, &abs) == 0;
    }
    uinput_setup setup{};
    setup.id.bustype = BUS_VIRTUAL;
    std::strncpy(setup.name, "telos conformance joystick", UINPUT_MAX_NAME_SIZE - 1);
    ok = ok && ::ioctl(ufd_, UI_DEV_SETUP, &setup) == 0 && ::ioctl(ufd_, UI_DEV_CREATE) == 0;
    char sysname[64] = {};
    ok = ok && ::ioctl(ufd_, UI_GET_SYSNAME(sizeof sysname), sysname) >= 0;
    const std::string node = ok ? event_node(sysname) : std::string();
    if (node.empty()) {
      unavailable_ = "uinput made no /dev/input/event node: " + std::string(std::strerror(errno));
      return;
    }
    const EvdevMapping m = conformance_mapping();
    input_ = std::make_unique<EvdevInput>(EvdevInput::open(node, m));
  }
  ~EvdevUinputBackend() override { disconnect(); }
  [[nodiscard]] std::string unavailable() const override { return unavailable_; }
  InputDevice& device() override { return *input_; }
  void deliver(const InputSample& s) override {
    write_frame(ufd_, s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the kernel hands them on
  }
  void disconnect() override {
    if (ufd_ < 0) return;
    (void)::ioctl(ufd_, UI_DEV_DESTROY);
    ::close(ufd_);
    ufd_ = -1;
  }

 private:
  // /dev/input/eventN of the uinput device `sysname`, once udev (or devtmpfs) made it (≤ 2 s).
  static std::string event_node(const std::string& sysname) {
    const auto dir = std::filesystem::path("/sys/devices/virtual/input") / sysname;
    for (int i = 0; i < 200; ++i) {
      std::error_code ec;
      for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const auto node = std::filesystem::path("/dev/input") / name;
        if (name.starts_with("event") && std::filesystem::exists(node)) return node.string();
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return {};
  }
  int ufd_ = -1;
  std::unique_ptr<EvdevInput> input_;
  std::string unavailable_;  // why no uinput device could be made (empty: it could)
};

class RecordedLogBackend final : public DeviceBackend {
 public:
  RecordedLogBackend() {
    const auto path = std::filesystem::path(::testing::TempDir()) / "conformance_device.csv";
    std::ofstream out(path);
    out << "t_s,x,y,twist,mode_button,pressure\n";
    const auto rows = device_script();
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const InputSample& s = rows[k];
      out << static_cast<double>(k) * kDeviceDt << ',' << s.x << ',' << s.y << ',' << s.twist << ','
          << (s.mode_button ? 1 : 0) << ",0\n";
    }
    out.close();
    input_ = std::make_unique<RecordedInput>(RecordedInput::load(path, kDeviceDt));
  }
  InputDevice& device() override { return *input_; }
  void deliver(const InputSample&) override {}
  void disconnect() override {}

 private:
  std::unique_ptr<RecordedInput> input_;
};

INSTANTIATE_TEST_SUITE_P(
    EveryDevice, InputDeviceConformance,
    ::testing::Values(
        NamedDevice{"evdev_pipe", [] { return std::make_unique<EvdevPipeBackend>(); }},
        NamedDevice{"evdev_uinput", [] { return std::make_unique<EvdevUinputBackend>(); }},
        NamedDevice{"recorded_log", [] { return std::make_unique<RecordedLogBackend>(); }}),
    conformance_test_name);

TEST(RecordedInput, BadLogsAreLocatedErrors) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return dir / name;
  };
  const auto message = [&](const std::filesystem::path& p) {
    try {
      (void)RecordedInput::load(p, kDeviceDt);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string h = "t_s,x,y,twist,mode_button,pressure\n";
  EXPECT_NE(message(write("h.csv", "t,x\n0,0\n")).find("h.csv:1"), std::string::npos);
  EXPECT_NE(message(write("r.csv", h + "0,0,0,0,0,0\n0.01,2,0,0,0,0\n")).find("r.csv:3"),
            std::string::npos);
  EXPECT_NE(message(write("r.csv", h + "0,0,0,0,0,0\n0.01,2,0,0,0,0\n")).find("x: expected"),
            std::string::npos);
  EXPECT_NE(message(write("t.csv", h + "0.1,0,0,0,0,0\n0.1,0,0,0,0,0\n")).find("t.csv:3:1: t_s"),
            std::string::npos);
  EXPECT_NE(message(write("b.csv", h + "0,0,0,0,0.5,0\n")).find("mode_button"), std::string::npos);
  EXPECT_NE(message(write("n.csv", h + "0,nan,0,0,0,0\n")).find("finite"), std::string::npos);
  EXPECT_NE(message(write("c.csv", h + "0,0,0,0,0\n")).find("expected 6 columns"),
            std::string::npos);
  EXPECT_NE(message(dir / "missing.csv").find("cannot open"), std::string::npos);
}

// The shared reader's labelled form plays in hardware too (the labels are the scenario's
// business there), and rows denser than the poll rate lose no press: between poll 0 (t = 0)
// and poll 1 (t = 0.01) the button goes down, up and down again — two presses.
TEST(RecordedInput, LabelledLogsPlayAndDenseRowsLoseNoPress) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "dense_labelled.csv";
  std::ofstream(path) << "t_s,x,y,twist,mode_button,pressure,goal\n"
                         "0,0,0,0,0,0,cup\n0.002,0,0,0,1,0,cup\n0.004,0,0,0,0,0,cup\n"
                         "0.006,0,0,0,1,0,cup\n0.008,0.5,0,0,0,0,cup\n";
  RecordedInput input = RecordedInput::load(path, kDeviceDt);
  EXPECT_EQ(input.poll().mode_presses, 0);
  const InputSample& second = input.poll();
  EXPECT_EQ(second.mode_presses, 2);
  EXPECT_FALSE(second.mode_button) << "released again at 0.008 s";
  EXPECT_EQ(second.x, 0.5);
  EXPECT_FALSE(input.poll().connected);
  EXPECT_EQ(input.fault(), InputFault::kEndOfFile) << "0.02 s: more than a tick past 0.008 s";
}

}  // namespace
}  // namespace telos::hardware
