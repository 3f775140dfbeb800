// RosRobotLink and RosJoyInput against real nodes through the master of the environment
// (tools/test.sh and .ci/run start one on 127.0.0.1). Each test starts its own stand-in driver
// (telos-fake-kinova-driver) or /joy replayer under a unique namespace, bounded in time, and
// kills it by PID on every way out. Without a reachable master every test fails, saying so.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "hardware/child_process.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/ros/ros_joy_input.hpp"
#include "telos/hardware/ros/ros_node.hpp"
#include "telos/hardware/ros/ros_robot_link.hpp"

namespace telos::hardware::ros {
namespace {

using testing::ChildProcess;

std::string master_uri() {
  const char* uri = std::getenv("ROS_MASTER_URI");
  return uri != nullptr ? uri : "(ROS_MASTER_URI unset)";
}

#define REQUIRE_MASTER()                                                                \
  ASSERT_TRUE(ros_master_reachable())                                                   \
      << "no ROS master answers at " << master_uri()                                    \
      << ": these tests need one on 127.0.0.1 (tools/test.sh and .ci/run start it; by " \
         "hand: roscore -p PORT and ROS_MASTER_URI=http://127.0.0.1:PORT)"

/// Holds the process's ROS node for the whole test program: ROS 1 initialises once per process,
/// so tests run together in one process share it (ctest runs each in its own).
class RosEnvironment final : public ::testing::Environment {
 public:
  void SetUp() override {
    if (ros_master_reachable()) node_ = RosNode::acquire({.name = "telos_graph_tests"});
  }
  void TearDown() override { node_.reset(); }

 private:
  std::shared_ptr<RosNode> node_;
};
[[maybe_unused]] ::testing::Environment* const kRosEnvironment =
    ::testing::AddGlobalTestEnvironment(new RosEnvironment);

/// A namespace no other test (or parallel ctest job) uses.
std::string unique_prefix(const char* what) {
  return "/telos_test_" + std::to_string(::getpid()) + "_" + what + "_driver";
}

/// The fake driver's exit line (after SIGTERM, or at its --max-s).
nlohmann::json exit_line(ChildProcess& driver) {
  driver.signal(SIGTERM);
  for (int i = 0; i < 20; ++i) {
    const auto line = driver.read_line(5.0);
    if (!line) break;
    const auto j = nlohmann::json::parse(*line, nullptr, false);
    if (j.is_object() && j.value("event", "") == "exit") return j;
  }
  return {};
}

struct LinkRun {
  HilResult result;
  RosLinkReport report;
};

/// A paced run of `ticks` with joint velocity `qdot` on every tick. These tests are of the link,
/// not of the machine's timing: the pacer catches up on up to 1,000 lost ticks (a loaded
/// machine) instead of ending the run after 10.
LinkRun run_against(const std::string& prefix, std::int64_t ticks,
                    const std::array<double, 6>& qdot) {
  RosLinkOptions options;
  options.prefix = prefix;
  RosRobotLink link(options);
  EXPECT_TRUE(link.wait_for_driver(10.0)) << "the fake driver did not connect";
  Bridge bridge(link, BridgeOptions{});
  Pacer pacer(PacerOptions{.max_ticks_behind = 1'000});
  LinkRun run;
  run.result = run_hil(pacer, bridge, HilRunOptions{.max_ticks = ticks}, [&](const HilTickInput&) {
    HilCommand c;
    c.velocity = qdot;
    return c;
  });
  run.report = link.report();
  return run;
}

ChildProcess start_driver(const std::string& prefix, std::vector<std::string> extra) {
  std::vector<std::string> args = {"--prefix", prefix, "--max-s", "15"};
  args.insert(args.end(), extra.begin(), extra.end());
  return ChildProcess(TELOS_FAKE_KINOVA_DRIVER, args);
}

void expect_ready(ChildProcess& driver) {
  const auto line = driver.read_line(10.0);
  ASSERT_TRUE(line) << "the fake driver printed nothing";
  EXPECT_NE(line->find("\"ready\""), std::string::npos) << *line;
}

// The link under test, not the machine: a loaded machine delays messages and ticks (the pacer may
// catch up, the driver's watchdog may hold the arm for a tick), so the rate is judged from the
// driver's own stamps of the states received and the motion from the driver's own count of the
// ticks it moved; the bounds still fail for a wrong rate, a link that loses messages or does not
// predict, or velocities in the wrong unit.
TEST(RosLink, TenHertzFeedbackIsPredictedBetweenMessages) {
  REQUIRE_MASTER();
  const std::string prefix = unique_prefix("predict");
  ChildProcess driver = start_driver(prefix, {"--rate-hz", "10"});
  expect_ready(driver);
  // 3 s at 0.2 rad/s on j1 and −0.1 rad/s on j3 (300 commands; the watchdog stops the arm 2
  // ticks after the last one).
  constexpr std::int64_t kTicks = 300;
  const LinkRun run = run_against(prefix, kTicks, {0.2, 0, -0.1, 0, 0, 0});
  EXPECT_EQ(run.result.stop, HilStop::kCompleted) << run.result.status_text();
  // 10 Hz by the stamps: about 30 states over 2.9 s. 5 Hz (every other message lost) or 20 Hz
  // and more (a driver publishing faster) fall outside.
  const RosLinkReport& r = run.report;
  const std::uint64_t states = r.joint_states - r.malformed_joint_states;
  ASSERT_GE(states, 20U) << "3 s of a 10 Hz driver";
  const double span_s = r.last_state_stamp_s - r.first_state_stamp_s;
  ASSERT_GT(span_s, 0.0);
  const double rate_hz = static_cast<double>(states - 1) / span_s;
  EXPECT_GE(rate_hz, 8.5) << states << " states in " << span_s << " s";
  EXPECT_LE(rate_hz, 11.5) << states << " states in " << span_s << " s";
  // Every tick without a new message was predicted: 9 of 10 at 10 Hz.
  EXPECT_GE(r.predicted_states, static_cast<std::uint64_t>(kTicks * 8 / 10));
  // A tick without state only once the feedback really was late (a gap past the timeout).
  if (run.result.bridge.max_ticks_without_state > 0) {
    EXPECT_GT(r.max_feedback_gap_s, RosLinkOptions{}.feedback_timeout_s)
        << run.result.status_text();
  }
  const nlohmann::json j = exit_line(driver);
  ASSERT_TRUE(j.is_object()) << "no exit line from the fake driver";
  EXPECT_TRUE(j["last_command_zero"].get<bool>()) << j.dump();
  const int commands = j["joint_commands"].get<int>();
  EXPECT_GE(commands, kTicks / 2) << j.dump();
  // The arm moved at the commanded velocities (deg/s on the wire, rad/s here) for every tick it
  // moved: home j1 = 4.80469, j3 = 1.002, plus 0.2 and −0.1 rad/s times those ticks' 10 ms. It
  // moves on a tick with a command at most 2 ticks old (its watchdog), so at most 2 ticks a
  // command when they come late.
  const int moving = j["ticks_moving"].get<int>();
  EXPECT_GE(moving, kTicks / 2) << j.dump();
  EXPECT_LE(moving, 2 * commands) << j.dump();
  EXPECT_NEAR(j["q"][0].get<double>(), 4.80469 + 0.2 * 0.01 * moving, 1e-6) << j.dump();
  EXPECT_NEAR(j["q"][2].get<double>(), 1.002 - 0.1 * 0.01 * moving, 1e-6) << j.dump();
}

TEST(RosLink, SilentDriverEndsTheRunWithMissingState) {
  REQUIRE_MASTER();
  const std::string prefix = unique_prefix("silent");
  ChildProcess driver = start_driver(prefix, {"--rate-hz", "10", "--stop-publishing-after-s", "1"});
  expect_ready(driver);
  const LinkRun run = run_against(prefix, 800, {0.1, 0, 0, 0, 0, 0});
  EXPECT_EQ(run.result.stop, HilStop::kMissingState) << run.result.status_text();
  // Silent from ~1 s of the driver's clock: predictions for feedback_timeout_s (0.3 s), then 10
  // ticks without state: the run ends well before its 8 s.
  EXPECT_LT(run.result.kernel_ticks, 300) << run.result.status_text();
  const nlohmann::json j = exit_line(driver);
  ASSERT_TRUE(j.is_object());
  EXPECT_TRUE(j["last_command_zero"].get<bool>()) << j.dump();
}

TEST(RosLink, DeadDriverEndsTheRunUnreachable) {
  REQUIRE_MASTER();
  const std::string prefix = unique_prefix("dead");
  ChildProcess driver = start_driver(prefix, {"--rate-hz", "100", "--die-after-s", "1"});
  expect_ready(driver);
  const LinkRun run = run_against(prefix, 800, {0.1, 0, 0, 0, 0, 0});
  EXPECT_EQ(run.result.stop, HilStop::kDriverUnreachable) << run.result.status_text();
  EXPECT_TRUE(run.report.driver_gone);
  // The ticks between the loss and the end of the run published zero, not the 0.1 rad/s asked.
  EXPECT_GT(run.report.zeroed_commands, 0U);
  EXPECT_LT(run.result.kernel_ticks, 300);
  const auto status = driver.wait(5.0);
  ASSERT_TRUE(status);
  EXPECT_EQ(WEXITSTATUS(*status), 3);
}

TEST(RosJoy, ReplayedStreamIsMappedAndItsEndIsAFault) {
  REQUIRE_MASTER();
  const std::string topic = "/telos_test_" + std::to_string(::getpid()) + "/joy";
  const std::string file = ::testing::TempDir() + "joy_" + std::to_string(::getpid()) + ".rec";
  {
    std::ofstream out(file);
    // Full forward on axis 1 from the start; button 0 pressed twice (each 20 ms); then neutral.
    out << "0.00 0 1 0 0 | 0\n0.10 0 1 0 0 | 1\n0.12 0 1 0 0 | 0\n0.30 0 1 0 0 | 1\n"
           "0.32 0 1 0 0 | 0\n0.50 0 0 0 0 | 0\n";
  }
  const JoyMapping mapping = JoyMapping::parse(
      "device joystick\naxis x 1\naxis y 0\naxis twist 3\nbutton mode 0\n", "test.joy");
  RosJoyInput input(topic, mapping);
  ChildProcess replay(TELOS_JOY_REPLAY, {file, "--topic", topic, "--wait-s", "10"});
  ASSERT_TRUE(input.wait_for_publisher(10.0));
  int presses = 0;
  double max_x = 0.0;
  bool neutral_at_end = false;
  // Poll at 100 Hz for at most 5 s: the replay lasts 0.5 s, then its publisher goes away.
  for (int i = 0; i < 500 && input.fault() == InputFault::kNone; ++i) {
    const InputSample& s = input.poll();
    presses += s.mode_presses;
    max_x = std::max(max_x, s.x);
    ::usleep(10'000);
  }
  const InputSample& after = input.poll();
  neutral_at_end = after.x == 0.0 && !after.mode_button && !after.connected;
  EXPECT_EQ(presses, 2);
  EXPECT_DOUBLE_EQ(max_x, 1.0);
  EXPECT_EQ(input.fault(), InputFault::kDeviceGone) << input.fault_message();
  EXPECT_TRUE(neutral_at_end);
  EXPECT_EQ(input.messages(), 6U);
  std::remove(file.c_str());
}

}  // namespace
}  // namespace telos::hardware::ros
