// The HIL loop against an in-process driver on a fake clock: deterministic checks of the
// telos-side safety rules (the same code runs against telos-fake-arm in fake_arm_test.cpp).
#include "telos/hardware/hil_loop.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "fake_wall_clock.hpp"
#include "in_process_link.hpp"

namespace telos::hardware {
namespace {

using testing::FakeWallClock;
using testing::InProcessLink;

struct Rig {
  explicit Rig(BridgeOptions bo = {}, PacerOptions po = {})
      : driver(ArmDriverOptions{}), link(driver), bridge(link, bo), pacer(po, clock) {
    clock.on_sleep = [this] { link.driver_tick(); };
  }
  HilResult run(std::int64_t ticks, const HilStep& step) {
    return run_hil(pacer, bridge, {.max_ticks = ticks}, step);
  }
  FakeWallClock clock;
  ArmDriver driver;
  InProcessLink link;
  Bridge bridge;
  Pacer pacer;
};

BridgeOptions bridge_options(std::int64_t missing = 10, std::int64_t first_timeout = 100,
                             std::int64_t stale = 25, std::int64_t latency_warning = 5) {
  BridgeOptions o;
  o.missing_state_ticks = missing;
  o.first_state_timeout_ticks = first_timeout;
  o.stale_state_ticks = stale;
  o.latency_warning_ticks = latency_warning;
  return o;
}

HilCommand joint_velocity(double v1) {
  HilCommand c;
  c.velocity = {v1, 0, 0, 0, 0, 0};
  return c;
}

bool has(const HilResult& r, std::string_view fault) {
  return std::find(r.faults.begin(), r.faults.end(), fault) != r.faults.end();
}

void expect_ends_with_stop(const InProcessLink& link, int repeats) {
  ASSERT_GE(link.sent.size(), static_cast<std::size_t>(repeats));
  for (std::size_t i = link.sent.size() - repeats; i < link.sent.size(); ++i) {
    EXPECT_NE(link.sent[i].flags & command_flags::kStop, 0);
    for (const double v : link.sent[i].velocity) EXPECT_EQ(v, 0.0);
  }
}

TEST(HilLoop, ClosedLoopIntegratesTheCommandedVelocity) {
  Rig rig;
  const double q0 = rig.driver.joints()[0];
  const HilResult r = rig.run(200, [](const HilTickInput& in) {
    EXPECT_NE(in.state, nullptr);
    return joint_velocity(0.1);
  });
  EXPECT_EQ(r.stop, HilStop::kCompleted) << r.status_text();
  EXPECT_EQ(r.kernel_ticks, 200);
  // Each command is applied at the driver tick after it is sent: 200 commands of 10 ms at
  // 0.1 rad/s move j1 by 0.1 * 0.01 * 200 = 0.2 rad. The stop commands go out before the next
  // driver tick, so nothing is held past the last one.
  EXPECT_NEAR(rig.driver.joints()[0] - q0, 0.2, 1e-9);
  expect_ends_with_stop(rig.link, 3);
  rig.link.driver_tick();
  EXPECT_EQ(rig.driver.applied_velocity()[0], 0.0) << "the stop is applied";
  EXPECT_TRUE(r.faults.empty()) << r.status_text();
  EXPECT_EQ(r.timing.overruns, 0);
  EXPECT_EQ(r.handshake_ticks, 1);
}

TEST(HilLoop, NonFiniteCommandsNeverReachTheDriver) {
  Rig rig;
  const HilResult r = rig.run(50, [](const HilTickInput& in) {
    return joint_velocity(in.tick % 5 == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.1);
  });
  EXPECT_EQ(r.stop, HilStop::kCompleted);
  EXPECT_EQ(r.bridge.non_finite, 10U);  // ticks 0, 5, …, 45
  EXPECT_TRUE(has(r, "non-finite-command"));
  for (const auto& c : rig.link.sent) {
    for (const double v : c.velocity) EXPECT_TRUE(std::isfinite(v));
  }
  EXPECT_EQ(rig.driver.counters().commands.malformed_total, 0U);
}

TEST(HilLoop, TooFastCommandsAreClampedAndFlagged) {
  Rig rig;
  const HilResult r = rig.run(10, [](const HilTickInput&) { return joint_velocity(5.0); });
  EXPECT_EQ(r.bridge.clamped, 10U);
  EXPECT_TRUE(has(r, "command-clamped"));
  EXPECT_NEAR(rig.link.sent[5].velocity[0], 36 * kDegree, 1e-12);
  EXPECT_NE(rig.link.sent[5].flags & command_flags::kClamped, 0);
}

TEST(HilLoop, SilentDriverEndsTheRunAfterTheMissingStateLimit) {
  Rig rig(bridge_options(10));
  const HilResult r = rig.run(1000, [&](const HilTickInput& in) {
    if (in.tick == 50) rig.link.mute = true;
    return joint_velocity(0.1);
  });
  EXPECT_EQ(r.stop, HilStop::kMissingState);
  // The state of driver tick 51 (made before tick 51's poll) was the last; ticks 51..61 have
  // none: at the 11th (> 10) the run stops, having run kernel ticks 0..60.
  EXPECT_EQ(r.kernel_ticks, 61);
  EXPECT_EQ(r.bridge.max_ticks_without_state, 11);
  EXPECT_TRUE(has(r, "missing-state"));
  expect_ends_with_stop(rig.link, 3);
  EXPECT_NE(r.status_text().find("missing-state"), std::string::npos);
}

TEST(HilLoop, KilledDriverIsNamedUnreachable) {
  Rig rig(bridge_options(5));
  const HilResult r = rig.run(1000, [&](const HilTickInput& in) {
    if (in.tick == 20) rig.link.dead = true;
    return joint_velocity(0.1);
  });
  EXPECT_EQ(r.stop, HilStop::kDriverUnreachable);
  EXPECT_TRUE(has(r, "driver-unreachable"));
}

TEST(HilLoop, NoDriverAtAllTimesOut) {
  Rig rig(bridge_options(10, 30));
  rig.link.mute = true;
  bool stepped = false;
  const HilResult r = rig.run(1000, [&](const HilTickInput&) {
    stepped = true;
    return HilCommand{};
  });
  EXPECT_EQ(r.stop, HilStop::kNoDriver);
  EXPECT_FALSE(stepped) << "the controller never runs without a state";
  // 30 paced ticks send zero while waiting; the 31st poll without a state ends the run.
  EXPECT_EQ(r.handshake_ticks, 30);
  for (const auto& c : rig.link.sent) {
    for (const double v : c.velocity) EXPECT_EQ(v, 0.0) << "only zero while waiting";
  }
}

TEST(HilLoop, StaleStateEndsTheRun) {
  Rig rig(bridge_options(10, 100, 8, 3));
  rig.link.delay_ticks = 10;
  const HilResult r = rig.run(1000, [](const HilTickInput&) { return joint_velocity(0.0); });
  EXPECT_EQ(r.stop, HilStop::kStaleState);
  EXPECT_GT(r.bridge.max_state_age_ticks, 8);
  EXPECT_TRUE(has(r, "state-latency"));
}

TEST(HilLoop, FallingBehindStopsSafelyWithoutABurst) {
  Rig rig({}, {.dt_s = 0.01, .max_ticks_behind = 3});
  const HilResult r = rig.run(1000, [&](const HilTickInput& in) {
    if (in.tick == 30) rig.clock.advance(55'000'000);  // a 55 ms hiccup: 4 whole ticks lost
    return joint_velocity(0.1);
  });
  EXPECT_EQ(r.stop, HilStop::kFellBehind);
  EXPECT_TRUE(r.timing.fell_behind);
  EXPECT_EQ(r.timing.slip, 4);
  EXPECT_EQ(r.kernel_ticks, 31) << "not one more tick after the hiccup";
  EXPECT_TRUE(has(r, "fell-behind"));
  // The hiccup's late tick is counted, but one late tick in 31 is not the overrun fault (> 5 %).
  EXPECT_EQ(r.timing.overruns, 1);
  EXPECT_FALSE(has(r, "overrun"));
  expect_ends_with_stop(rig.link, 3);
}

TEST(HilLoop, OverrunsAreACountAndAFaultOnlyAboveTheirShareOfTicks) {
  // A step that takes 11.5 ms makes the next tick start 1.5 ms late: over the 1 ms threshold,
  // less than a whole tick (nothing is lost).
  const auto run_with_late_ticks = [](int every) {
    Rig rig;
    return rig.run(200, [&](const HilTickInput& in) {
      if (in.tick > 0 && in.tick % every == 0) rig.clock.advance(11'500'000);
      return joint_velocity(0.0);
    });
  };
  const HilResult few = run_with_late_ticks(50);  // ticks 50, 100, 150: 3 of ~200, 1.5 %
  EXPECT_EQ(few.stop, HilStop::kCompleted);
  EXPECT_EQ(few.timing.overruns, 3);
  EXPECT_FALSE(few.overrun_fault);
  EXPECT_FALSE(has(few, "overrun"));
  EXPECT_EQ(few.status_text(), "completed");
  EXPECT_NE(few.overrun_text().find("3 overruns (> 1 ms late) of "), std::string::npos);
  EXPECT_NE(few.overrun_text().find(", within the 5 % allowed"), std::string::npos);

  const HilResult many = run_with_late_ticks(10);  // 19 of ~200, 9.5 %
  EXPECT_EQ(many.timing.overruns, 19);
  EXPECT_TRUE(many.overrun_fault);
  EXPECT_TRUE(has(many, "overrun"));
  EXPECT_NE(many.overrun_text().find(", more than the 5 % allowed"), std::string::npos);
  EXPECT_NE(many.to_json().find("\"overrun_fault\":true"), std::string::npos);
}

TEST(HilLoop, ControllerVerdictsEndTheRun) {
  Rig a;
  const HilResult done = a.run(1000, [](const HilTickInput& in) {
    HilCommand c = joint_velocity(0.1);
    if (in.tick == 9) {
      c.verdict = HilCommand::Verdict::kFinish;
      c.message = "goal reached";
    }
    return c;
  });
  EXPECT_EQ(done.stop, HilStop::kCompleted);
  EXPECT_EQ(done.kernel_ticks, 10);
  EXPECT_EQ(done.message, "goal reached");

  Rig b;
  const HilResult failed = b.run(1000, [](const HilTickInput&) {
    HilCommand c;
    c.verdict = HilCommand::Verdict::kFail;
    c.message = "planner found no path";
    return c;
  });
  EXPECT_EQ(failed.stop, HilStop::kControllerFailed);
  EXPECT_EQ(failed.status_text(), "controller-failed (planner found no path)");
  const nlohmann::json j = nlohmann::json::parse(failed.to_json());
  EXPECT_EQ(j["status"], "controller-failed");
  EXPECT_EQ(j["commands"]["stop"], 3);
}

}  // namespace
}  // namespace telos::hardware
