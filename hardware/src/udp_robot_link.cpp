#include "telos/hardware/udp_robot_link.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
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

/// A socket address of either family.
struct SocketAddress {
  sockaddr_storage storage{};
  socklen_t length = 0;
  [[nodiscard]] int family() const { return storage.ss_family; }
  [[nodiscard]] const sockaddr* get() const { return reinterpret_cast<const sockaddr*>(&storage); }
};

SocketAddress to_sockaddr(const std::string& host, std::uint16_t port, const std::string& what) {
  SocketAddress a;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&a.storage);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&a.storage);
  if (inet_pton(AF_INET, host.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(port);
    a.length = sizeof(sockaddr_in);
  } else if (inet_pton(AF_INET6, host.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(port);
    a.length = sizeof(sockaddr_in6);
  } else {
    throw InputError(
        InputLocation(what),
        "expected an IPv4 address like 127.0.0.1 or an IPv6 address like ::1, got '" + host + "'");
  }
  return a;
}

bool is_loopback(const sockaddr* a) {
  if (a->sa_family == AF_INET) {
    const auto* v4 = reinterpret_cast<const sockaddr_in*>(a);
    return (ntohl(v4->sin_addr.s_addr) >> 24) == 127;
  }
  if (a->sa_family == AF_INET6) {
    return IN6_IS_ADDR_LOOPBACK(&reinterpret_cast<const sockaddr_in6*>(a)->sin6_addr);
  }
  return false;
}

std::string numeric_host(const sockaddr* a) {
  std::array<char, INET6_ADDRSTRLEN> text{};
  const void* addr =
      a->sa_family == AF_INET
          ? static_cast<const void*>(&reinterpret_cast<const sockaddr_in*>(a)->sin_addr)
          : static_cast<const void*>(&reinterpret_cast<const sockaddr_in6*>(a)->sin6_addr);
  return inet_ntop(a->sa_family, addr, text.data(), text.size()) != nullptr ? text.data() : "";
}

/// A host name that must resolve to loopback addresses only: the first IPv4 one, else the first.
std::string resolve_loopback(const std::string& name, const InputLocation& where) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(name.c_str(), nullptr, &hints, &found);
  if (rc != 0 || found == nullptr) {
    throw InputError(where, "cannot resolve the host '" + name + "' (" + gai_strerror(rc) +
                                "); expected 127.0.0.1, [::1] or a name of the loopback");
  }
  std::string v4;
  std::string any;
  std::string outside;
  for (const addrinfo* i = found; i != nullptr; i = i->ai_next) {
    const std::string text = numeric_host(i->ai_addr);
    if (!is_loopback(i->ai_addr)) {
      if (outside.empty()) outside = text;
      continue;
    }
    if (any.empty()) any = text;
    if (v4.empty() && i->ai_family == AF_INET) v4 = text;
  }
  ::freeaddrinfo(found);
  if (!outside.empty() || any.empty()) {
    throw InputError(where, "the host '" + name + "' resolves to " +
                                (outside.empty() ? std::string("no usable address") : outside) +
                                "; a host name must resolve to the loopback only (give a "
                                "numeric address otherwise)");
  }
  return v4.empty() ? any : v4;
}

}  // namespace

UdpEndpoint parse_udp_url(std::string_view url) {
  const InputLocation where{std::string(url)};
  constexpr std::string_view kScheme = "udp://";
  if (!url.starts_with(kScheme)) {
    throw InputError(where, "expected udp://HOST:PORT");
  }
  const std::string_view rest = url.substr(kScheme.size());
  std::string_view host;
  std::string_view port_part;
  if (rest.starts_with('[')) {  // an IPv6 address: [::1]:PORT
    const auto close = rest.find(']');
    if (close == std::string_view::npos || close + 1 >= rest.size() || rest[close + 1] != ':') {
      throw InputError(where, "expected udp://[IPv6]:PORT, e.g. udp://[::1]:40001");
    }
    host = rest.substr(1, close - 1);
    port_part = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string_view::npos || colon == 0) {
      throw InputError(where, "expected udp://HOST:PORT (missing ':PORT')");
    }
    host = rest.substr(0, colon);
    port_part = rest.substr(colon + 1);
    if (host.find(':') != std::string_view::npos) {
      throw InputError(where, "an IPv6 address needs brackets: udp://[" + std::string(host) +
                                  "]:" + std::string(port_part));
    }
  }
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_part.data(), port_part.data() + port_part.size(), port);
  if (ec != std::errc{} || end != port_part.data() + port_part.size() || port < 1 || port > 65535) {
    throw InputError(where, "expected a port in 1..65535, got '" + std::string(port_part) + "'");
  }
  UdpEndpoint e;
  e.host = std::string(host);
  e.port = static_cast<std::uint16_t>(port);
  in6_addr probe{};
  const bool numeric = inet_pton(AF_INET, e.host.c_str(), &probe) == 1 ||
                       inet_pton(AF_INET6, e.host.c_str(), &probe) == 1;
  if (!numeric) {
    if (rest.starts_with('[')) {
      throw InputError(where, "expected an IPv6 address in brackets, got '" + e.host + "'");
    }
    e.host = resolve_loopback(e.host, where);
  }
  (void)to_sockaddr(e.host, e.port, std::string(url));
  return e;
}

UdpRobotLink::UdpRobotLink(UdpLinkOptions options) : options_(std::move(options)) {
  const SocketAddress remote =
      to_sockaddr(options_.driver.host, options_.driver.port, "udp link driver address");
  if (options_.local_host.empty()) {
    options_.local_host = remote.family() == AF_INET6 ? "::1" : "127.0.0.1";
  }
  const SocketAddress local = to_sockaddr(options_.local_host, 0, "udp link local address");
  if (options_.driver.port == 0) {
    throw InputError(InputLocation(describe()), "driver port must be in 1..65535");
  }
  if (local.family() != remote.family()) {
    throw InputError(InputLocation(describe()), "the local address " + options_.local_host +
                                                    " and the driver's are of "
                                                    "different families (IPv4 / IPv6)");
  }
  fd_ = ::socket(remote.family(), SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    throw InputError(InputLocation(describe()),
                     std::string("cannot open a UDP socket: ") + std::strerror(errno));
  }
  if (::bind(fd_, local.get(), local.length) != 0 ||
      ::connect(fd_, remote.get(), remote.length) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    throw InputError(InputLocation(describe()),
                     std::string("cannot bind/connect the UDP socket: ") + std::strerror(err));
  }
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len) == 0) {
    local_port_ =
        ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<const sockaddr_in6*>(&bound)->sin6_port
                                          : reinterpret_cast<const sockaddr_in*>(&bound)->sin_port);
  }
}

UdpRobotLink::~UdpRobotLink() {
  if (fd_ >= 0) ::close(fd_);
}

std::string UdpRobotLink::describe() const {
  const bool v6 = options_.driver.host.find(':') != std::string::npos;
  return "udp://" + (v6 ? "[" + options_.driver.host + "]" : options_.driver.host) + ":" +
         std::to_string(options_.driver.port);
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
