#pragma once
// One conformance suite for every InputDevice: the same scripted session (neutral, forward,
// a press while deflected, a release with twist, another press, then the device goes away) is
// played through each implementation, which must report it sample by sample, count each press
// once, and after the loss read neutral and disconnected with a one-line fault, for good.
//
// A test program includes this header once, defines a `DeviceBackend` for each device it can
// make, and instantiates the suite with them:
//
//     INSTANTIATE_TEST_SUITE_P(EveryDevice, InputDeviceConformance,
//                              ::testing::Values(NamedDevice{"name", factory}, ...),
//                              conformance_test_name);
//
// tests/hardware/input_device_conformance_test.cpp runs evdev (through a pipe and, where the
// kernel allows, on a uinput device) and the recorded device log;
// tests/hardware/ros/ros_joy_conformance_test.cpp runs the ROS /joy input.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "telos/hardware/input_device.hpp"
#include "telos/hardware/input_sample.hpp"

namespace telos::hardware {
namespace {

/// The device period of the script, s (one sample per poll).
constexpr double kDeviceDt = 0.01;

inline InputSample scripted(double x, double y, double twist, bool button) {
  InputSample s;
  s.x = x;
  s.y = y;
  s.twist = twist;
  s.mode_button = button;
  return s;
}

/// The session every device plays: one sample per poll, then the loss of the device.
inline std::vector<InputSample> device_script() {
  return {scripted(0, 0, 0, false), scripted(1, 0, 0, false), scripted(1, -1, 0, true),
          scripted(0, 0, 0.5, false), scripted(0, 0, 0, true)};
}

/// A device under test and the means to make it deliver the script.
class DeviceBackend {
 public:
  virtual ~DeviceBackend() = default;
  /// Why this device cannot be made on this machine (the test is skipped, saying so); empty
  /// when it can.
  [[nodiscard]] virtual std::string unavailable() const { return {}; }
  virtual InputDevice& device() = 0;
  /// Makes `s` the device's state before the next poll (a no-op for a recording).
  virtual void deliver(const InputSample& s) = 0;
  /// The device goes away (a no-op for a recording, which plays out).
  virtual void disconnect() = 0;
};

/// A backend's factory (nullptr: it failed, and said why with a test failure).
using DeviceFactory = std::function<std::unique_ptr<DeviceBackend>()>;
struct NamedDevice {
  const char* name;
  DeviceFactory make;
};
[[maybe_unused]] void PrintTo(const NamedDevice& n, std::ostream* os) { *os << n.name; }
/// The test name of an instantiation: the device's name.
[[maybe_unused]] std::string conformance_test_name(
    const ::testing::TestParamInfo<NamedDevice>& info) {
  return info.param.name;
}

class InputDeviceConformance : public ::testing::TestWithParam<NamedDevice> {
 protected:
  /// The backend of this instantiation, or nullptr after a failure or a skip.
  std::unique_ptr<DeviceBackend> make_backend() {
    auto backend = GetParam().make();
    if (!backend) {
      ADD_FAILURE() << GetParam().name << ": the device could not be made";
      return nullptr;
    }
    if (const std::string why = backend->unavailable(); !why.empty()) {
      skipped_ = why;
      return nullptr;
    }
    return backend;
  }
  std::string skipped_;
};

#define TELOS_CONFORMANCE_BACKEND(backend)                     \
  auto backend = make_backend();                               \
  if (!backend && !skipped_.empty()) GTEST_SKIP() << skipped_; \
  ASSERT_NE(backend, nullptr)

TEST_P(InputDeviceConformance, ReportsTheSessionSampleBySample) {
  TELOS_CONFORMANCE_BACKEND(backend);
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
  TELOS_CONFORMANCE_BACKEND(backend);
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
  TELOS_CONFORMANCE_BACKEND(backend);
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

#undef TELOS_CONFORMANCE_BACKEND

}  // namespace
}  // namespace telos::hardware
