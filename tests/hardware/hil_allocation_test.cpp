// A HIL tick allocates no heap memory: the bridge's poll-and-send over the UDP link and the
// driver core's receive-and-step. This binary counts every global operator new.
#include <gtest/gtest.h>

#include <cstdlib>

#include "support/counting_new.hpp"
#include "support/udp_driver_socket.hpp"
#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/udp_robot_link.hpp"

namespace telos::hardware {
namespace {

TEST(HilAllocation, BridgeAndDriverTicksAllocateNothing) {
  // A plain socket plays the driver's transport; the driver core runs in this thread.
  telos::test::UdpDriverSocket socket;
  ASSERT_TRUE(socket.bound());
  UdpRobotLink link({.driver = {"127.0.0.1", socket.port()}});
  Bridge bridge(link, BridgeOptions{});
  ArmDriver driver(ArmDriverOptions{});
  Pacer pacer({.dt_s = 0.001, .max_ticks_behind = 1'000'000});

  const std::array<double, 6> v = {0.1, 0, 0, 0, 0, 0.2};
  const auto tick = [&](std::int64_t k) {
    (void)pacer.next();
    (void)bridge.begin_tick(k);
    bridge.send(k, v, 0.0);
    socket.tick(driver, link.local_port());
  };
  for (std::int64_t k = 0; k < 10; ++k) tick(k);  // warm-up
  const long before = telos::test::allocation_count();
  for (std::int64_t k = 10; k < 210; ++k) tick(k);
  const long after = telos::test::allocation_count();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(link.counters().states.accepted, 150U) << "the loop really exchanged packets";
  EXPECT_GT(driver.counters().applied, 150U);
}

}  // namespace
}  // namespace telos::hardware
