// One conformance suite for every RobotLink (docs/design.md, "Interfaces and conformance"): the UDP
// link against a plain socket playing the driver on 127.0.0.1, and the in-process link the HIL-loop
// tests use. A ROS link joins by adding a harness.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <memory>
#include <thread>

#include "in_process_link.hpp"
#include "telos/core/input_error.hpp"
#include "telos/hardware/udp_robot_link.hpp"

namespace telos::hardware {
namespace {

/// A link plus a way to play its driver.
class LinkHarness {
 public:
  virtual ~LinkHarness() = default;
  virtual RobotLink& link() = 0;
  /// Makes `datagram` arrive at the link as if the driver sent it.
  virtual void from_driver(std::span<const std::uint8_t> datagram) = 0;
  /// Every command that reached the driver so far, parsed.
  virtual std::vector<CommandPacket> at_driver() = 0;
  /// The driver goes away.
  virtual void kill_driver() = 0;
  /// Lets datagrams in flight land (UDP on loopback: well under 20 ms).
  virtual void settle() {}
};

/// The driver is a real UDP socket on the loopback, of IPv4 (127.0.0.1) or IPv6 (::1).
class UdpHarness final : public LinkHarness {
 public:
  explicit UdpHarness(bool ipv6 = false) {
    const int family = ipv6 ? AF_INET6 : AF_INET;
    fd_ = ::socket(family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    EXPECT_GE(fd_, 0);
    sockaddr_storage a{};
    socklen_t len = 0;
    if (ipv6) {
      auto* v6 = reinterpret_cast<sockaddr_in6*>(&a);
      v6->sin6_family = AF_INET6;
      v6->sin6_addr = in6addr_loopback;
      len = sizeof(sockaddr_in6);
    } else {
      auto* v4 = reinterpret_cast<sockaddr_in*>(&a);
      v4->sin_family = AF_INET;
      v4->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      len = sizeof(sockaddr_in);
    }
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), len), 0);
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    const std::uint16_t port = ntohs(ipv6 ? reinterpret_cast<sockaddr_in6*>(&a)->sin6_port
                                          : reinterpret_cast<sockaddr_in*>(&a)->sin_port);
    link_ = std::make_unique<UdpRobotLink>(
        UdpLinkOptions{.driver = {ipv6 ? "::1" : "127.0.0.1", port}});
    to_link_ = a;
    to_link_len_ = len;
    if (ipv6) {
      reinterpret_cast<sockaddr_in6*>(&to_link_)->sin6_port = htons(link_->local_port());
    } else {
      reinterpret_cast<sockaddr_in*>(&to_link_)->sin_port = htons(link_->local_port());
    }
  }
  ~UdpHarness() override {
    if (fd_ >= 0) ::close(fd_);
  }
  RobotLink& link() override { return *link_; }
  void from_driver(std::span<const std::uint8_t> d) override {
    EXPECT_EQ(
        ::sendto(fd_, d.data(), d.size(), 0, reinterpret_cast<sockaddr*>(&to_link_), to_link_len_),
        static_cast<ssize_t>(d.size()));
  }
  std::vector<CommandPacket> at_driver() override {
    settle();
    std::array<std::uint8_t, 512> buf{};
    while (true) {
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n < 0) break;
      received_.push_back(
          parse_command(std::span<const std::uint8_t>(buf.data(), static_cast<std::size_t>(n)))
              .packet);
    }
    return received_;
  }
  void kill_driver() override {
    ::close(fd_);
    fd_ = -1;
  }
  void settle() override { std::this_thread::sleep_for(std::chrono::milliseconds(20)); }

 private:
  int fd_ = -1;
  std::unique_ptr<UdpRobotLink> link_;
  sockaddr_storage to_link_{};
  socklen_t to_link_len_ = 0;
  std::vector<CommandPacket> received_;
};

class InProcessHarness final : public LinkHarness {
 public:
  InProcessHarness() : driver_(ArmDriverOptions{}), link_(driver_) {}
  RobotLink& link() override { return link_; }
  void from_driver(std::span<const std::uint8_t> d) override { link_.inject(d); }
  std::vector<CommandPacket> at_driver() override { return link_.dead ? kept_ : link_.sent; }
  void kill_driver() override {
    kept_ = link_.sent;
    link_.dead = true;
  }

 private:
  ArmDriver driver_;
  testing::InProcessLink link_;
  std::vector<CommandPacket> kept_;
};

using Factory = std::function<std::unique_ptr<LinkHarness>()>;

class RobotLinkConformance : public ::testing::TestWithParam<Factory> {
 protected:
  void SetUp() override { h_ = GetParam()(); }
  std::unique_ptr<LinkHarness> h_;
};

StateBytes state(std::uint32_t seq, double q1 = 0.0) {
  StatePacket s;
  s.sequence = seq;
  s.joint_angle[0] = q1;
  return encode_state(s);
}

TEST_P(RobotLinkConformance, CommandsArriveIntactAndInOrder) {
  std::vector<CommandPacket> sent;
  for (std::uint32_t i = 1; i <= 5; ++i) {
    CommandPacket c;
    c.sequence = i;
    c.tick = i - 1;
    c.velocity = {0.01 * i, 0, 0, 0, 0, -0.02};
    EXPECT_TRUE(h_->link().send(c));
    sent.push_back(c);
  }
  EXPECT_EQ(h_->at_driver(), sent);
  EXPECT_EQ(h_->link().counters().commands_sent, 5U);
}

TEST_P(RobotLinkConformance, PollReturnsTheNewestAndCountsTheRest) {
  h_->from_driver(state(1, 0.1));
  h_->from_driver(state(3, 0.3));
  h_->from_driver(state(2, 0.2));  // late
  h_->from_driver(state(3, 0.3));  // duplicate
  StateBytes bad = state(4, 0.4);
  bad[100] ^= 0x01;  // corrupted
  h_->from_driver(bad);
  h_->from_driver(std::span<const std::uint8_t>(bad.data(), 7));  // truncated
  h_->settle();
  const std::optional<StatePacket> s = h_->link().poll();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->sequence, 3U);
  EXPECT_DOUBLE_EQ(s->joint_angle[0], 0.3);
  const ReceiveCounters& c = h_->link().counters().states;
  EXPECT_EQ(c.datagrams, 6U);
  EXPECT_EQ(c.accepted, 2U);
  EXPECT_EQ(c.out_of_order, 1U);
  EXPECT_EQ(c.duplicates, 1U);
  EXPECT_EQ(c.malformed_total, 2U);
  EXPECT_EQ(c.malformed[static_cast<int>(PacketError::kBadChecksum)], 1U);
  EXPECT_EQ(c.lost, 0U) << "2 arrived, late";
  EXPECT_FALSE(h_->link().poll().has_value()) << "nothing new since";
}

TEST_P(RobotLinkConformance, PollNeverBlocks) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(h_->link().poll().has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
  EXPECT_FALSE(h_->link().peer_unreachable());
}

TEST_P(RobotLinkConformance, AKilledDriverIsReportedUnreachable) {
  h_->kill_driver();
  CommandPacket c;
  c.sequence = 1;
  (void)h_->link().send(c);
  h_->settle();
  (void)h_->link().poll();
  (void)h_->link().send(c);
  (void)h_->link().poll();
  EXPECT_TRUE(h_->link().peer_unreachable());
  EXPECT_GT(h_->link().counters().refused, 0U);
  EXPECT_FALSE(h_->link().describe().empty());
}

INSTANTIATE_TEST_SUITE_P(
    Links, RobotLinkConformance,
    ::testing::Values(Factory([] { return std::make_unique<UdpHarness>(); }),
                      Factory([] { return std::make_unique<InProcessHarness>(); }),
                      Factory([] { return std::make_unique<UdpHarness>(true); })),
    [](const ::testing::TestParamInfo<Factory>& info) {
      return std::string(info.index == 0 ? "Udp" : info.index == 1 ? "InProcess" : "UdpIpv6");
    });

TEST(UdpUrl, ParsesAndRejectsWithTheReason) {
  const UdpEndpoint e = parse_udp_url("udp://127.0.0.1:40001");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 40001);
  const auto message = [](const char* url) {
    try {
      (void)parse_udp_url(url);
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("tcp://127.0.0.1:1").find("expected udp://HOST:PORT"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1").find("missing ':PORT'"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:0").find("port in 1..65535"), std::string::npos);
  EXPECT_NE(message("udp://127.0.0.1:70000").find("port in 1..65535"), std::string::npos);
  // IPv6 in brackets, and host names that resolve to the loopback only.
  const UdpEndpoint v6 = parse_udp_url("udp://[::1]:40002");
  EXPECT_EQ(v6.host, "::1");
  EXPECT_EQ(v6.port, 40002);
  const UdpEndpoint local = parse_udp_url("udp://localhost:40003");
  EXPECT_TRUE(local.host == "127.0.0.1" || local.host == "::1") << local.host;
  EXPECT_EQ(local.port, 40003);
  EXPECT_NE(message("udp://::1:5").find("needs brackets: udp://[::1]:5"), std::string::npos);
  EXPECT_NE(message("udp://[::1]5").find("expected udp://[IPv6]:PORT"), std::string::npos);
  EXPECT_NE(message("udp://[localhost]:5").find("IPv6 address in brackets"), std::string::npos);
  EXPECT_NE(message("udp://[::1]:0").find("port in 1..65535"), std::string::npos);
}

TEST(UdpUrl, DescribesAnIpv6DriverInBrackets) {
  const UdpRobotLink link(UdpLinkOptions{.driver = parse_udp_url("udp://[::1]:40004")});
  EXPECT_EQ(link.describe(), "udp://[::1]:40004");
}

}  // namespace
}  // namespace telos::hardware
