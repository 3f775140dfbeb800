// A HIL tick allocates no heap memory: the bridge's poll-and-send over the UDP link and the
// driver core's receive-and-step. This binary counts every global operator new.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdlib>

#include "support/counting_new.hpp"
#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/pacer.hpp"
#include "telos/hardware/udp_robot_link.hpp"

namespace telos::hardware {
namespace {

TEST(HilAllocation, BridgeAndDriverTicksAllocateNothing) {
  // A plain socket plays the driver's transport; the driver core runs in this thread.
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  UdpRobotLink link({.driver = {"127.0.0.1", ntohs(a.sin_port)}});
  sockaddr_in to_link = a;
  to_link.sin_port = htons(link.local_port());
  Bridge bridge(link, BridgeOptions{});
  ArmDriver driver(ArmDriverOptions{});
  Pacer pacer({.dt_s = 0.001, .max_ticks_behind = 1'000'000});

  const std::array<double, 6> v = {0.1, 0, 0, 0, 0, 0.2};
  std::array<std::uint8_t, 256> buf{};
  const auto tick = [&](std::int64_t k) {
    (void)pacer.next();
    (void)bridge.begin_tick(k);
    bridge.send(k, v, 0.0);
    while (true) {
      const ssize_t n = ::recv(fd, buf.data(), buf.size(), 0);
      if (n < 0) break;
      driver.receive(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)));
    }
    driver.step();
    const StateBytes s = encode_state(driver.make_state());
    ::sendto(fd, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to_link), sizeof to_link);
  };
  for (std::int64_t k = 0; k < 10; ++k) tick(k);  // warm-up
  const long before = telos::test::allocation_count();
  for (std::int64_t k = 10; k < 210; ++k) tick(k);
  const long after = telos::test::allocation_count();
  ::close(fd);
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(link.counters().states.accepted, 150U) << "the loop really exchanged packets";
  EXPECT_GT(driver.counters().applied, 150U);
}

TEST(HilAllocation, TheCounterSeesAnAllocation) {
  const long before = telos::test::allocation_count();
  int* volatile p = new int(3);  // volatile: the compiler may not elide this allocation
  const long after = telos::test::allocation_count();
  delete p;
  EXPECT_EQ(after - before, 1);
}

}  // namespace
}  // namespace telos::hardware
