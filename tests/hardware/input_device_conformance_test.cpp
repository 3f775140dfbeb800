// One conformance suite for every InputDevice: the same scripted session (neutral, forward,
// a press while deflected, a release with twist, another press, then the device goes away) is
// played through each implementation, which must report it sample by sample, count each press
// once, and after the loss read neutral and disconnected with a one-line fault, for good.
// Backends: evdev through a pipe of real `struct input_event` records, evdev on a real kernel
// input device made with uinput (skipped, with the reason, where /dev/uinput cannot be used, as
// in most containers), and a recorded device log written to a file. (The ROS /joy input runs
// the same script in tests/hardware/ros.)
#include <gtest/gtest.h>
#include <fcntl.h>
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

constexpr double kDeviceDt = 0.01;

InputSample scripted(double x, double y, double twist, bool button) {
  InputSample s;
  s.x = x;
  s.y = y;
  s.twist = twist;
  s.mode_button = button;
  return s;
}

/// The session every device plays: one sample per poll, then the loss of the device.
std::vector<InputSample> device_script() {
  return {scripted(0, 0, 0, false), scripted(1, 0, 0, false), scripted(1, -1, 0, true),
          scripted(0, 0, 0.5, false), scripted(0, 0, 0, true)};
}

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

/// A device under test and the means to make it deliver the script.
class DeviceBackend {
 public:
  virtual ~DeviceBackend() = default;
  virtual InputDevice& device() = 0;
  /// Makes `s` the device's state before the next poll (a no-op for a recording).
  virtual void deliver(const InputSample& s) = 0;
  /// The device goes away (a no-op for a recording, which plays out).
  virtual void disconnect() = 0;
};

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

// Why a uinput device cannot be made here (empty: it can); the uinput backend is skipped then.
std::string g_uinput_unavailable;

// A real kernel input device: events written to /dev/uinput come out of /dev/input/eventN, which
// EvdevInput opens as it would a joystick; destroying the device unplugs it (ENODEV).
class EvdevUinputBackend final : public DeviceBackend {
 public:
  EvdevUinputBackend() {
    ufd_ = ::open("/dev/uinput", O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (ufd_ < 0) {
      g_uinput_unavailable = std::string("cannot open /dev/uinput: ") + std::strerror(errno);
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
      g_uinput_unavailable = "uinput made no /dev/input/event node: " + std::string(std::strerror(errno));
      return;
    }
    const EvdevMapping m = conformance_mapping();
    input_ = std::make_unique<EvdevInput>(EvdevInput::open(node, m));
  }
  ~EvdevUinputBackend() override { disconnect(); }
  [[nodiscard]] bool available() const { return input_ != nullptr; }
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

using DeviceFactory = std::function<std::unique_ptr<DeviceBackend>()>;
struct NamedDevice {
  const char* name;
  DeviceFactory make;
};
void PrintTo(const NamedDevice& n, std::ostream* os) { *os << n.name; }

class InputDeviceConformance : public ::testing::TestWithParam<NamedDevice> {};

TEST_P(InputDeviceConformance, ReportsTheSessionSampleBySample) {
  auto backend = GetParam().make();
  if (!backend) GTEST_SKIP() << g_uinput_unavailable;
  const auto rows = device_script();
  const int expected_presses[] = {0, 0, 1, 0, 1};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    backend->deliver(rows[k]);
    const InputSample& s = backend->device().poll();
    EXPECT_TRUE(s.connected) << "poll " << k;
    EXPECT_NEAR(s.x, rows[k].x, 1e-9) << "poll " << k;
    EXPECT_NEAR(s.y, rows[k].y, 1e-9) << "poll " << k;
    EXPECT_NEAR(s.twist, rows[k].twist, 1e-9) << "poll " << k;
    EXPECT_EQ(s.mode_button, rows[k].mode_button) << "poll " << k;
    EXPECT_EQ(s.mode_presses, expected_presses[k]) << "each press counts once, poll " << k;
    EXPECT_EQ(backend->device().fault(), InputFault::kNone);
    EXPECT_TRUE(backend->device().fault_message().empty());
  }
}

TEST_P(InputDeviceConformance, APollWithNothingNewKeepsTheStateAndCountsNoPress) {
  auto backend = GetParam().make();
  if (!backend) GTEST_SKIP() << g_uinput_unavailable;
  const auto rows = device_script();
  backend->deliver(rows[0]);
  (void)backend->device().poll();
  backend->deliver(rows[1]);
  (void)backend->device().poll();
  backend->deliver(rows[2]);
  EXPECT_EQ(backend->device().poll().mode_presses, 1);
  // The recording moves on by itself; a live device holds its last state.
  const InputSample& again = backend->device().poll();
  EXPECT_EQ(again.mode_presses, 0) << "a held button is not pressed again";
  EXPECT_TRUE(again.connected);
}

TEST_P(InputDeviceConformance, ALostDeviceReadsNeutralAndDisconnectedForGood) {
  auto backend = GetParam().make();
  if (!backend) GTEST_SKIP() << g_uinput_unavailable;
  for (const InputSample& s : device_script()) {
    backend->deliver(s);
    (void)backend->device().poll();
  }
  backend->disconnect();
  // A recording plays out one tick after its last row: within a few polls either way.
  for (int i = 0; i < 3 && backend->device().fault() == InputFault::kNone; ++i) {
    (void)backend->device().poll();
  }
  ASSERT_NE(backend->device().fault(), InputFault::kNone);
  const std::string message = backend->device().fault_message();
  EXPECT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  EXPECT_NE(message.find(std::string(input_fault_name(backend->device().fault()))),
            std::string::npos)
      << message;
  for (int i = 0; i < 5; ++i) {
    const InputSample& s = backend->device().poll();
    EXPECT_FALSE(s.connected);
    EXPECT_EQ(s.x, 0.0);
    EXPECT_EQ(s.y, 0.0);
    EXPECT_EQ(s.twist, 0.0);
    EXPECT_EQ(s.pressure, 0.0);
    EXPECT_FALSE(s.mode_button);
    EXPECT_EQ(s.mode_presses, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryDevice, InputDeviceConformance,
    ::testing::Values(
        NamedDevice{"evdev_pipe", [] { return std::make_unique<EvdevPipeBackend>(); }},
        NamedDevice{"evdev_uinput",
                    []() -> std::unique_ptr<DeviceBackend> {
                      auto b = std::make_unique<EvdevUinputBackend>();
                      if (!b->available()) return nullptr;
                      return b;
                    }},
        NamedDevice{"recorded_log", [] { return std::make_unique<RecordedLogBackend>(); }}),
    [](const auto& info) { return std::string(info.param.name); });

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
