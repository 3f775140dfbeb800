#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "telos/hardware/packet_receiver.hpp"
#include "telos/hardware/protocol.hpp"

namespace telos::hardware {

/// Transport-level counters of a link (the receive side is in `ReceiveCounters`).
struct LinkCounters {
  std::uint64_t commands_sent = 0;
  std::uint64_t send_errors = 0;     ///< sends that failed (counted, never thrown)
  std::uint64_t receive_errors = 0;  ///< receive calls that failed other than "nothing there"
  std::uint64_t refused = 0;         ///< ECONNREFUSED: nothing listens at the driver's address
  std::uint64_t oversize = 0;        ///< datagrams longer than any packet (counted malformed too)
  ReceiveCounters states;            ///< what became of the state datagrams
};

/// A bidirectional link to a robot driver: the telos UDP protocol (UdpRobotLink) or the
/// kinova-ros driver's topics (hardware/ros, RosRobotLink), one command out and states back.
/// Implementations never block and never throw once constructed.
class RobotLink {
 public:
  virtual ~RobotLink() = default;
  /// Sends one command. @pre the command is already safe (see `make_safe`). Returns false when
  /// the transport refused it (counted in `counters()`).
  virtual bool send(const CommandPacket& command) = 0;
  /// Takes every datagram that has arrived since the last call and returns the newest state that
  /// moved the sequence forward, or nothing if none did.
  virtual std::optional<StatePacket> poll() = 0;
  [[nodiscard]] virtual const LinkCounters& counters() const = 0;
  /// True after the transport reported that no driver listens (e.g. it was killed).
  [[nodiscard]] virtual bool peer_unreachable() const = 0;
  /// Where the link goes, e.g. "udp://127.0.0.1:40001".
  [[nodiscard]] virtual std::string describe() const = 0;
};

}  // namespace telos::hardware
