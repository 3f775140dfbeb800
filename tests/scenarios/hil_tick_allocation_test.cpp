// An HIL tick against the UDP link allocates no heap memory: the bridge's poll of a real
// 127.0.0.1 socket, the trial's kernel tick on the measured state (every phase, the collision
// guard included, 2 goals, all estimators) and the command sent back. Its own binary:
// support/counting_new.cpp replaces the global operator new.
#include <gtest/gtest.h>

#include "support/counting_new.hpp"
#include "support/source_tree.hpp"
#include "support/udp_driver_socket.hpp"
#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/hil_loop.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/udp_robot_link.hpp"
#include "telos/scenarios/hil_trial.hpp"

namespace telos::scenarios {
namespace {

// A trial of `ticks` ticks, and a plain socket playing the driver's transport (the driver core
// runs in this thread), after the handshake: zero commands until the first state.
struct UdpRig {
  explicit UdpRig(std::int64_t ticks)
      : scenario(load_scenario(test::paper_scenario("task1-joystick.yaml"),
                               {parse_override("planner.name=straight-line")})),
        trial(scenario, options(ticks), 1),
        link({.driver = {"127.0.0.1", socket.port()}}),
        bridge(link, hardware::BridgeOptions{}),
        driver(hardware::ArmDriverOptions{}) {
    for (int i = 0; i < 100 && !bridge.latest_state(); ++i) {
      (void)bridge.begin_tick(-1);
      bridge.send(-1, {}, 0.0);
      driver_tick();
    }
    if (bridge.latest_state()) trial.prepare(*bridge.latest_state());
  }
  void driver_tick() { socket.tick(driver, link.local_port()); }
  static HilTrialOptions options(std::int64_t ticks) {
    HilTrialOptions o;
    o.trial_ticks = ticks;
    return o;
  }

  Scenario scenario;
  HilTrial trial;
  test::UdpDriverSocket socket;
  hardware::UdpRobotLink link;
  hardware::Bridge bridge;
  hardware::ArmDriver driver;
};

TEST(HilTickAllocation, AnHilTickAgainstTheUdpLinkAllocatesNothing) {
  UdpRig rig(1000);
  ASSERT_TRUE(rig.socket.bound());
  ASSERT_TRUE(rig.bridge.latest_state());
  ASSERT_FALSE(rig.trial.moved());
  HilTrial& trial = rig.trial;
  hardware::Bridge& bridge = rig.bridge;
  hardware::UdpRobotLink& link = rig.link;
  hardware::ArmDriver& driver = rig.driver;
  const auto driver_tick = [&] { rig.driver_tick(); };
  const auto tick = [&](std::int64_t k) {
    const std::optional<hardware::StatePacket> fresh = bridge.begin_tick(k);
    hardware::HilTickInput in;
    in.tick = k;
    in.state = &*bridge.latest_state();
    in.fresh = fresh.has_value();
    const hardware::HilCommand cmd = trial.step(in, nullptr);
    bridge.send(k, cmd.velocity, cmd.gripper_rate);
    driver_tick();
  };
  for (std::int64_t k = 0; k < 20; ++k) tick(k);  // warm-up: first plans, first inference
  const long before = test::allocation_count();
  for (std::int64_t k = 20; k < 320; ++k) tick(k);
  const long after = test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(trial.trial_ticks_run(), 320);
  EXPECT_EQ(bridge.stop(), hardware::HilStop::kRunning);
  EXPECT_GT(link.counters().states.accepted, 250U) << "the loop really exchanged packets";
  EXPECT_GT(driver.counters().ticks_moving, 100) << "the operator moved the arm";
}

// The same ticks as a run steps them: Kernel::run with a HilSession's hooks (the pacer's wait,
// the bridge's poll before each tick; the command out in the monitor).
TEST(HilTickAllocation, ATrialThroughKernelRunAllocatesNothingPerTick) {
  UdpRig rig(320);
  ASSERT_TRUE(rig.bridge.latest_state());
  ASSERT_FALSE(rig.trial.moved());
  HilTrial& trial = rig.trial;
  hardware::Bridge& bridge = rig.bridge;
  hardware::ArmDriver& driver = rig.driver;
  const auto driver_tick = [&] { rig.driver_tick(); };
  const hardware::HilRunOptions loop{.max_ticks = trial.max_loop_ticks()};
  hardware::Pacer pacer({.dt_s = 0.001, .max_ticks_behind = 1'000'000});
  hardware::HilSession session(pacer, bridge, loop);
  long before = -1;
  long after = -1;
  HilTickHooks hooks;
  hooks.after_tick = [&](std::int64_t k, const Context<SimState>&, const hardware::HilTickInput&) {
    driver_tick();
    if (k == 19) before = test::allocation_count();  // warm-up: first plans, first inference
    if (k == 319) after = test::allocation_count();
  };
  trial.run(session, hooks);
  ASSERT_GE(before, 0);
  ASSERT_GE(after, 0);
  EXPECT_EQ(after - before, 0);
  EXPECT_EQ(trial.trial_ticks_run(), 320);
  const hardware::HilResult result = session.result();
  EXPECT_EQ(result.stop, hardware::HilStop::kCompleted) << result.status_text();
  EXPECT_EQ(result.bridge.stop_commands, 3U) << "the run ended with the stop commands";
  EXPECT_GT(driver.counters().ticks_moving, 100) << "the operator moved the arm";
}

}  // namespace
}  // namespace telos::scenarios
