// Hardware-in-the-loop against telos-fake-arm as a real child process on 127.0.0.1: a paced closed
// loop, then each injected fault. Every run is bounded (the arm has --max-s, the loop a tick
// count, every wait a timeout) and the arm is stopped by PID.
//
// Tolerances: counters that telos (or the arm's driver core) observed are compared with what the
// arm injected. They agree exactly except for packets before the first and after the last one a
// receiver saw (no gap to notice) and packets still in flight when a side stopped looking:
// kEdge packets.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <thread>

#include "child_process.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/udp_robot_link.hpp"

namespace telos::hardware {
namespace {

using nlohmann::json;
using testing::ChildProcess;

constexpr std::int64_t kEdge = 5;
constexpr double kSpeed = 0.1;  // rad/s on j1: well inside the 36°/s limit

struct Trial {
  HilResult result;
  json arm;                    // the arm's exit counters
  std::optional<int> status;   // its wait status
  double q1_moved = 0.0;       // telos's last reported j1 minus its first, rad
  CommandPacket last_command;  // the last command telos sent
};

struct TrialOptions {
  std::vector<std::string> arm_flags;
  std::int64_t ticks = 150;
  BridgeOptions bridge;
  /// Called at each kernel tick with the arm's process (to kill it, for instance).
  std::function<void(std::int64_t, ChildProcess&)> at_tick;
  double settle_s = 0.05;  ///< time for the stop commands to land before the arm is stopped
};

Trial run_trial(const TrialOptions& o) {
  std::vector<std::string> args = {"--port", "0", "--max-s", "8", "--seed", "7"};
  args.insert(args.end(), o.arm_flags.begin(), o.arm_flags.end());
  ChildProcess arm(TELOS_FAKE_ARM, args);
  Trial t;
  const auto hello = arm.read_line(5.0);
  EXPECT_TRUE(hello.has_value()) << "telos-fake-arm did not start";
  if (!hello) return t;
  const auto port = json::parse(*hello).at("port").get<std::uint16_t>();

  UdpRobotLink link({.driver = {"127.0.0.1", port}});
  Bridge bridge(link, o.bridge);
  // A shared 2-core machine: tolerate load here (the pacer's own limits are tested elsewhere).
  Pacer pacer({.dt_s = 0.01, .overrun_threshold_s = 0.001, .max_ticks_behind = 100});
  std::optional<double> q1_first;
  double q1_last = 0.0;
  t.result = run_hil(pacer, bridge, {.max_ticks = o.ticks}, [&](const HilTickInput& in) {
    for (const double q : in.state->joint_angle) EXPECT_TRUE(std::isfinite(q));
    if (!q1_first) q1_first = in.state->joint_angle[0];
    q1_last = in.state->joint_angle[0];
    if (o.at_tick) o.at_tick(in.tick, arm);
    HilCommand c;
    c.velocity = {kSpeed, 0, 0, 0, 0, 0};
    return c;
  });
  t.last_command = bridge.last_command();
  t.q1_moved = q1_first ? q1_last - *q1_first : 0.0;
  std::this_thread::sleep_for(std::chrono::duration<double>(o.settle_s));
  arm.signal(SIGTERM);
  t.status = arm.wait(5.0);
  EXPECT_TRUE(t.status.has_value()) << "telos-fake-arm did not exit";
  while (const auto line = arm.read_line(1.0)) {
    const json j = json::parse(*line, nullptr, false);
    if (!j.is_discarded() && j.value("event", "") == "exit") t.arm = j;
  }
  return t;
}

bool has(const HilResult& r, std::string_view fault) {
  return std::find(r.faults.begin(), r.faults.end(), fault) != r.faults.end();
}

// What must hold under every fault: nothing non-finite ever reached the arm, the arm never moved
// on a command older than the watchdog allows (2 ticks: at most 1 tick of hold), and it ends
// standing still.
void expect_safe(const Trial& t) {
  ASSERT_FALSE(t.arm.is_null()) << "no exit counters from telos-fake-arm";
  EXPECT_EQ(t.arm["driver"]["non_finite"], 0);
  EXPECT_LE(t.arm["driver"]["max_stale_motion_ticks"].get<int>(), 1);
  for (const auto& v : t.arm["final"]["velocity"]) EXPECT_EQ(v.get<double>(), 0.0);
  EXPECT_GE(t.result.bridge.stop_commands, 3U);
}

// |observed − injected| within `edge`, observed never above injected.
void expect_counts(std::uint64_t observed, const json& injected, const char* what,
                   std::int64_t edge = kEdge) {
  const auto inj = injected.get<std::int64_t>();
  const auto obs = static_cast<std::int64_t>(observed);
  EXPECT_LE(obs, inj) << what;
  EXPECT_LE(inj - obs, edge) << what << ": observed " << obs << ", injected " << inj;
}

TEST(FakeArm, PacedClosedLoopIntegratesTheCommand) {
  // 3 s at 100 Hz, 0.1 rad/s on j1. The arm integrates each tick it moves: j1 turns by exactly
  // ticks_moving × 0.1 rad/s × 0.01 s. Two free-running 100 Hz loops sometimes deliver 0 or 2
  // commands in one driver tick (a held tick, then a superseded one), which cancels out; ticks
  // telos loses to load are held for at most one tick each. So ticks_moving is 300 give or take
  // the superseded commands and the ticks lost: about 0.3 rad.
  TrialOptions o;
  o.ticks = 300;
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  EXPECT_EQ(t.result.kernel_ticks, 300);
  const auto moving = t.arm["driver"]["ticks_moving"].get<std::int64_t>();
  const auto superseded = t.arm["driver"]["superseded"].get<std::int64_t>();
  const double arm_q1 = t.arm["final"]["joints"][0].get<double>() - 4.80469;
  EXPECT_NEAR(arm_q1, static_cast<double>(moving) * kSpeed * 0.01, 1e-9);
  EXPECT_GE(moving, 300 - superseded - 2);
  EXPECT_LE(moving, 300 + t.result.timing.slip + superseded + 2);
  EXPECT_NEAR(arm_q1, 0.3, 0.03);
  // What telos saw last is at most a few ticks behind the arm's final angle.
  EXPECT_NEAR(t.q1_moved, arm_q1, 0.005);
  EXPECT_EQ(t.arm["driver"]["malformed"], 0);
  EXPECT_EQ(t.result.link.states.malformed_total, 0U);
  EXPECT_FALSE(has(t.result, "state-loss")) << t.result.status_text();
  EXPECT_EQ(t.status.has_value() && WIFEXITED(*t.status) ? WEXITSTATUS(*t.status) : -1, 0);
}

void loss_trial(double loss, bool may_stop, std::int64_t edge) {
  TrialOptions o;
  o.arm_flags = {"--loss", std::to_string(loss)};
  const Trial t = run_trial(o);
  expect_safe(t);
  const json& inj = t.arm["injected"];
  expect_counts(t.result.link.states.lost, inj["states"]["lost"], "states lost", edge);
  expect_counts(t.arm["driver"]["lost"].get<std::uint64_t>(), inj["commands"]["lost"],
                "commands lost", edge);
  EXPECT_GT(inj["states"]["lost"].get<int>(), 0);
  EXPECT_TRUE(has(t.result, "state-loss")) << t.result.status_text();
  if (may_stop) {
    EXPECT_TRUE(t.result.stop == HilStop::kCompleted || t.result.stop == HilStop::kMissingState)
        << t.result.status_text();
  } else {
    EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  }
}

TEST(FakeArm, TenPercentLoss) { loss_trial(0.1, false, kEdge); }

TEST(FakeArm, FiftyPercentLossTripsTheWatchdog) {
  // Two lost commands in a row (p = 0.25 per tick) stop the arm by watchdog: it happens.
  loss_trial(0.5, true, 12);
}

TEST(FakeArm, FiftyPercentLossWatchdogIsSeenOnBothSides) {
  TrialOptions o;
  o.arm_flags = {"--loss", "0.5"};
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_GT(t.arm["driver"]["watchdog_trips"].get<int>(), 0);
  EXPECT_TRUE(has(t.result, "driver-watchdog")) << t.result.status_text();
}

TEST(FakeArm, LatencySpikesStopTheArmWithinTheWatchdog) {
  // 50 ms spikes (±5 ms) of 0.1 s every 0.5 s, both directions: at each spike's start no
  // command arrives for ~5 ticks, so the watchdog stops the arm after 2; telos sees old state.
  TrialOptions o;
  o.arm_flags = {"--latency-ms",    "50",  "--jitter-ms", "5",
                 "--spike-every-s", "0.5", "--spike-s",   "0.1"};
  o.settle_s = 0.15;
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  EXPECT_GT(t.arm["injected"]["commands"]["delayed"].get<int>(), 0);
  EXPECT_GE(t.arm["driver"]["watchdog_trips"].get<int>(), 1);
  EXPECT_GE(t.result.bridge.max_state_age_ticks, 6);  // ~50 ms one way, 10 ms ticks
  EXPECT_TRUE(has(t.result, "state-latency")) << t.result.status_text();
}

TEST(FakeArm, DuplicatesAreDroppedAndCounted) {
  TrialOptions o;
  o.arm_flags = {"--duplicate", "0.1"};
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  const json& inj = t.arm["injected"];
  EXPECT_GT(inj["states"]["duplicated"].get<int>(), 0);
  expect_counts(t.result.link.states.duplicates, inj["states"]["duplicated"], "state duplicates");
  expect_counts(t.arm["driver"]["duplicates"].get<std::uint64_t>(), inj["commands"]["duplicated"],
                "command duplicates");
  EXPECT_TRUE(has(t.result, "duplicate-state"));
  const auto moving = t.arm["driver"]["ticks_moving"].get<std::int64_t>();
  const double arm_q1 = t.arm["final"]["joints"][0].get<double>() - 4.80469;
  EXPECT_NEAR(arm_q1, static_cast<double>(moving) * kSpeed * 0.01, 1e-9)
      << "duplicates change nothing";
}

TEST(FakeArm, ReorderedPacketsAreDroppedAndCounted) {
  TrialOptions o;
  o.arm_flags = {"--reorder", "0.1"};
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  const json& inj = t.arm["injected"];
  EXPECT_GT(inj["states"]["reordered"].get<int>(), 0);
  expect_counts(t.result.link.states.out_of_order, inj["states"]["reordered"], "late states");
  expect_counts(t.arm["driver"]["out_of_order"].get<std::uint64_t>(), inj["commands"]["reordered"],
                "late commands");
  EXPECT_TRUE(has(t.result, "out-of-order-state"));
}

TEST(FakeArm, CorruptedBytesAreRejected) {
  TrialOptions o;
  o.arm_flags = {"--corrupt", "0.05"};
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kCompleted) << t.result.status_text();
  const json& inj = t.arm["injected"];
  EXPECT_GT(inj["states"]["corrupted"].get<int>(), 0);
  expect_counts(t.result.link.states.malformed_total, inj["states"]["corrupted"],
                "malformed states");
  expect_counts(t.arm["driver"]["malformed"].get<std::uint64_t>(), inj["commands"]["corrupted"],
                "malformed commands");
  EXPECT_TRUE(has(t.result, "corrupt-state"));
}

TEST(FakeArm, StallIsAMissingStateFault) {
  // The arm freezes 0.4 s after it starts, for 0.5 s: telos ends the run once 10 ticks passed
  // without state, sending stop commands that the arm applies when it wakes.
  TrialOptions o;
  o.arm_flags = {"--stall-after-s", "0.4", "--stall-s", "0.5"};
  o.ticks = 300;
  o.settle_s = 0.6;
  const Trial t = run_trial(o);
  expect_safe(t);
  EXPECT_EQ(t.result.stop, HilStop::kMissingState) << t.result.status_text();
  EXPECT_EQ(t.result.bridge.max_ticks_without_state, 11);
  EXPECT_LT(t.result.kernel_ticks, 80);  // ~40 ticks before the stall + 11
  EXPECT_GT(t.arm["stalled_ticks"].get<int>(), 0);
  EXPECT_GT(t.arm["driver"]["stop_commands"].get<int>(), 0);
  EXPECT_TRUE(has(t.result, "missing-state"));
}

TEST(FakeArm, KilledDriverIsUnreachable) {
  TrialOptions o;
  o.ticks = 300;
  o.at_tick = [](std::int64_t tick, ChildProcess& arm) {
    if (tick == 40) arm.signal(SIGKILL);
  };
  const Trial t = run_trial(o);
  EXPECT_EQ(t.result.stop, HilStop::kDriverUnreachable) << t.result.status_text();
  EXPECT_LT(t.result.kernel_ticks, 40 + 20);
  EXPECT_GT(t.result.link.refused, 0U);
  EXPECT_TRUE(has(t.result, "driver-unreachable"));
  EXPECT_TRUE(t.status && WIFSIGNALED(*t.status) && WTERMSIG(*t.status) == SIGKILL);
  EXPECT_TRUE(t.arm.is_null()) << "a killed process prints nothing";
  EXPECT_NE(t.last_command.flags & command_flags::kStop, 0) << "telos still ends with a stop";
  for (const double v : t.last_command.velocity) EXPECT_EQ(v, 0.0);
}

TEST(FakeArm, DriverThatDiesIsUnreachableAndItsCountersAgree) {
  TrialOptions o;
  o.arm_flags = {"--die-after-s", "0.5"};
  o.ticks = 300;
  const Trial t = run_trial(o);
  EXPECT_EQ(t.result.stop, HilStop::kDriverUnreachable) << t.result.status_text();
  ASSERT_FALSE(t.arm.is_null());
  EXPECT_EQ(t.arm["reason"], "died");
  EXPECT_TRUE(t.status && WIFEXITED(*t.status) && WEXITSTATUS(*t.status) == 3);
  // Every state the arm sent before dying reached telos (no faults injected, loopback).
  EXPECT_EQ(t.result.link.states.accepted + t.result.link.states.duplicates,
            t.arm["states_sent"].get<std::uint64_t>());
  EXPECT_EQ(t.arm["driver"]["non_finite"], 0);
}

}  // namespace
}  // namespace telos::hardware
