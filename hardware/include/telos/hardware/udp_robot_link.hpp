#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "telos/hardware/robot_link.hpp"

namespace telos::hardware {

/// A UDP address: a numeric IPv4 or IPv6 host and a port.
struct UdpEndpoint {
  std::string host = "127.0.0.1";  ///< dotted quad, or IPv6 text without brackets ("::1")
  std::uint16_t port = 0;
};

/// Parses "udp://HOST:PORT" (PORT in 1..65535). HOST is an IPv4 address (`127.0.0.1`), an IPv6
/// address in brackets (`[::1]`), or a host name that resolves to loopback addresses only
/// (`localhost`, looked up in the system's host table): it becomes the first IPv4 loopback
/// address it resolves to, else `::1`. A name that resolves to anything but loopback, or not at
/// all, is rejected. Throws `telos::InputError` naming the URL and what was expected.
[[nodiscard]] UdpEndpoint parse_udp_url(std::string_view url);

struct UdpLinkOptions {
  UdpEndpoint driver;  ///< where the driver listens
  /// The address telos binds (port chosen by the OS); empty: the loopback address of the
  /// driver's family (127.0.0.1 or ::1).
  std::string local_host{};
};

/// The protocol over a connected, non-blocking IPv4 or IPv6 UDP socket. Connecting means only
/// datagrams from the driver's address are received and a dead driver shows up as ECONNREFUSED.
class UdpRobotLink final : public RobotLink {
 public:
  /// Opens and connects the socket. Throws `telos::InputError` when the address is invalid or
  /// the socket cannot be bound.
  explicit UdpRobotLink(UdpLinkOptions options);
  ~UdpRobotLink() override;
  UdpRobotLink(const UdpRobotLink&) = delete;
  UdpRobotLink& operator=(const UdpRobotLink&) = delete;

  bool send(const CommandPacket& command) override;
  std::optional<StatePacket> poll() override;
  [[nodiscard]] const LinkCounters& counters() const override { return counters_; }
  [[nodiscard]] bool peer_unreachable() const override { return unreachable_; }
  [[nodiscard]] std::string describe() const override;
  /// The local port the OS chose.
  [[nodiscard]] std::uint16_t local_port() const { return local_port_; }

 private:
  void note_error(int err, bool sending);

  UdpLinkOptions options_;
  int fd_ = -1;
  std::uint16_t local_port_ = 0;
  bool unreachable_ = false;
  LinkCounters counters_;
  PacketReceiver<StatePacket> receiver_{&parse_state};
};

}  // namespace telos::hardware
