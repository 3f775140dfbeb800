#include "telos/hardware/udp_robot_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

sockaddr_in to_sockaddr(const std::string& host, std::uint16_t port, const std::string& what) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) {
    throw InputError(InputLocation(what),
                     "expected an IPv4 address like 127.0.0.1, got '" + host + "'");
  }
  return a;
}

}  // namespace

UdpEndpoint parse_udp_url(std::string_view url) {
  const InputLocation where{std::string(url)};
  constexpr std::string_view kScheme = "udp://";
  if (!url.starts_with(kScheme)) {
    throw InputError(where, "expected udp://HOST:PORT");
  }
  const std::string_view rest = url.substr(kScheme.size());
  const auto colon = rest.rfind(':');
  if (colon == std::string_view::npos || colon == 0) {
    throw InputError(where, "expected udp://HOST:PORT (missing ':PORT')");
  }
  const std::string_view port_text = rest.substr(colon + 1);
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc{} || end != port_text.data() + port_text.size() || port < 1 || port > 65535) {
    throw InputError(where, "expected a port in 1..65535, got '" + std::string(port_text) + "'");
  }
  UdpEndpoint e;
  e.host = std::string(rest.substr(0, colon));
  e.port = static_cast<std::uint16_t>(port);
  (void)to_sockaddr(e.host, e.port, std::string(url));
  return e;
}

UdpRobotLink::UdpRobotLink(UdpLinkOptions options) : options_(std::move(options)) {
  const sockaddr_in local = to_sockaddr(options_.local_host, 0, "udp link local address");
  const sockaddr_in remote =
      to_sockaddr(options_.driver.host, options_.driver.port, "udp link driver address");
  if (options_.driver.port == 0) {
    throw InputError(InputLocation(describe()), "driver port must be in 1..65535");
  }
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw InputError(InputLocation(describe()),
                     std::string("cannot open a UDP socket: ") + std::strerror(errno));
  }
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0 ||
      ::connect(fd_, reinterpret_cast<const sockaddr*>(&remote), sizeof remote) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(InputLocation(describe()),
                     std::string("cannot bind/connect the UDP socket: ") + std::strerror(err));
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len) == 0) {
    local_port_ = ntohs(bound.sin_port);
  }
}

UdpRobotLink::~UdpRobotLink() {
  if (fd_ >= 0) ::close(fd_);
}

std::string UdpRobotLink::describe() const {
  return "udp://" + options_.driver.host + ":" + std::to_string(options_.driver.port);
}

void UdpRobotLink::note_error(int err, bool sending) {
  if (err == ECONNREFUSED) {
    ++counters_.refused;
    unreachable_ = true;
    return;
  }
  if (sending) {
    ++counters_.send_errors;
  } else {
    ++counters_.receive_errors;
  }
}

bool UdpRobotLink::send(const CommandPacket& command) {
  const CommandBytes bytes = encode_command(command);
  const ssize_t n = ::send(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(bytes.size())) {
    ++counters_.commands_sent;
    return true;
  }
  note_error(n < 0 ? errno : EMSGSIZE, true);
  if (n >= 0) ++counters_.send_errors;
  return false;
}

std::optional<StatePacket> UdpRobotLink::poll() {
  std::optional<StatePacket> fresh;
  // One byte more than the largest packet, so that an oversize datagram is seen as such.
  std::array<std::uint8_t, kMaxPacketSize + 1> buffer{};
  for (int i = 0; i < 1024; ++i) {  // bounded: a flood cannot hold the tick
    const ssize_t n = ::recv(fd_, buffer.data(), buffer.size(), MSG_DONTWAIT | MSG_TRUNC);
    if (n < 0) {
      const int err = errno;
      if (err == EAGAIN || err == EWOULDBLOCK) break;
      if (err == EINTR) continue;
      note_error(err, false);
      if (err == ECONNREFUSED) continue;  // the error is consumed; data may follow
      break;
    }
    auto size = static_cast<std::size_t>(n);
    if (size > buffer.size()) {
      ++counters_.oversize;
      size = buffer.size();
    }
    if (receiver_.offer(std::span<const std::uint8_t>(buffer.data(), size)) == Receipt::kAccepted) {
      fresh = receiver_.newest();
      unreachable_ = false;
    }
  }
  counters_.states = receiver_.counters();
  return fresh;
}

}  // namespace telos::hardware
