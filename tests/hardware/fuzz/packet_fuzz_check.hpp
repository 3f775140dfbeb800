#pragma once
// The property the packet fuzzer checks on every input, shared by the libFuzzer target and the
// corpus test of the default build: parsing any bytes never reads out of bounds (the sanitizers
// watch), no datagram is both a command and a state, and whatever parses re-encodes to exactly
// the same bytes (so nothing is accepted that the protocol does not define).

#include <cstdio>
#include <cstdlib>
#include <span>
#include <vector>

#include "telos/hardware/crc32.hpp"
#include "telos/hardware/packet_receiver.hpp"
#include "telos/hardware/protocol.hpp"

namespace telos::hardware::fuzz {

inline void require(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "packet fuzz check failed: %s\n", what);
    std::abort();
  }
}

inline void check_one(std::span<const std::uint8_t> bytes) {
  const Parsed<CommandPacket> c = parse_command(bytes);
  const Parsed<StatePacket> s = parse_state(bytes);
  require(!(c.ok() && s.ok()), "a datagram parsed as both kinds");
  if (c.ok()) {
    const CommandBytes again = encode_command(c.packet);
    require(bytes.size() == again.size() && std::equal(again.begin(), again.end(), bytes.begin()),
            "an accepted command does not re-encode to its bytes");
  } else {
    require(c.packet == CommandPacket{}, "a rejected command leaked fields");
  }
  if (s.ok()) {
    const StateBytes again = encode_state(s.packet);
    require(bytes.size() == again.size() && std::equal(again.begin(), again.end(), bytes.begin()),
            "an accepted state does not re-encode to its bytes");
  }
  // The receivers see the same bytes twice: the second time is never accepted.
  PacketReceiver<StatePacket> states(&parse_state);
  const Receipt first = states.offer(bytes);
  const Receipt second = states.offer(bytes);
  require(first != Receipt::kAccepted || second == Receipt::kDuplicate, "a duplicate accepted");
}

/// `check_one` on the bytes as given and, for packet-sized inputs, once more with a valid CRC in
/// the last four bytes, so that the checks behind the checksum get explored too.
inline void check_with_resigned(std::span<const std::uint8_t> bytes) {
  check_one(bytes);
  if (bytes.size() != kCommandPacketSize && bytes.size() != kStatePacketSize) return;
  std::vector<std::uint8_t> signed_copy(bytes.begin(), bytes.end());
  const std::size_t n = signed_copy.size() - 4;
  const std::uint32_t crc = crc32(std::span<const std::uint8_t>(signed_copy.data(), n));
  for (std::size_t i = 0; i < 4; ++i)
    signed_copy[n + i] = static_cast<std::uint8_t>(crc >> (8 * i));
  check_one(signed_copy);
}

}  // namespace telos::hardware::fuzz
