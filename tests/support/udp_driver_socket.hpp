// A driver's side of the UDP link in a test's own thread: a socket bound to a free 127.0.0.1
// port and an ArmDriver core behind it, ticked by the test (no child process, no clock).
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <span>

#include "telos/hardware/arm_driver.hpp"
#include "telos/hardware/protocol.hpp"

namespace telos::test {

class UdpDriverSocket {
 public:
  UdpDriverSocket() : fd_(::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0)) {
    address_.sin_family = AF_INET;
    address_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    bound_ = ::bind(fd_, reinterpret_cast<sockaddr*>(&address_), sizeof address_) == 0;
    socklen_t len = sizeof address_;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address_), &len);
  }
  ~UdpDriverSocket() { ::close(fd_); }
  UdpDriverSocket(const UdpDriverSocket&) = delete;
  UdpDriverSocket& operator=(const UdpDriverSocket&) = delete;

  [[nodiscard]] bool bound() const { return bound_; }
  /// The port telos's link sends commands to.
  [[nodiscard]] std::uint16_t port() const { return ntohs(address_.sin_port); }

  /// One driver tick: every command datagram that arrived goes to `driver`, the driver steps,
  /// and its state goes to the link listening on 127.0.0.1:`link_port`. Allocates nothing.
  void tick(hardware::ArmDriver& driver, std::uint16_t link_port) {
    while (true) {
      const ssize_t n = ::recv(fd_, buffer_.data(), buffer_.size(), 0);
      if (n < 0) break;
      driver.receive(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(n)));
    }
    driver.step();
    const hardware::StateBytes s = hardware::encode_state(driver.make_state());
    sockaddr_in to = address_;
    to.sin_port = htons(link_port);
    ::sendto(fd_, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
  }

 private:
  int fd_;
  sockaddr_in address_{};
  bool bound_ = false;
  std::array<std::uint8_t, 256> buffer_{};
};

}  // namespace telos::test
