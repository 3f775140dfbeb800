#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "telos/hardware/protocol.hpp"

namespace telos::hardware {

/// What a receiver did with the datagrams offered to it. The sum of `accepted`, `malformed_total`,
/// `duplicates` and `out_of_order` is `datagrams`.
struct ReceiveCounters {
  std::uint64_t datagrams = 0;  ///< offered
  std::uint64_t accepted = 0;   ///< valid and newer than every packet before: may be acted on
  std::uint64_t malformed_total = 0;
  std::array<std::uint64_t, kPacketErrorCount> malformed{};  ///< by `PacketError`
  std::uint64_t duplicates = 0;                              ///< a sequence number seen before
  std::uint64_t out_of_order = 0;  ///< older than the newest accepted one (arrived late)
  std::uint64_t lost = 0;          ///< sequence numbers skipped and never seen so far
  friend bool operator==(const ReceiveCounters&, const ReceiveCounters&) = default;
};

/// Verdict on one datagram.
enum class Receipt : std::uint8_t { kAccepted, kMalformed, kDuplicate, kOutOfOrder };

/// Parses datagrams of one kind and keeps only those that move the sequence forward. Duplicates
/// and late packets are told apart within a window of the last 64 sequence numbers (older ones
/// count as out of order). Sequence numbers do not wrap (2^32 ticks is 497 days at 100 Hz).
/// Allocates nothing.
template <class Packet>
class PacketReceiver {
 public:
  using ParseFn = Parsed<Packet> (*)(std::span<const std::uint8_t>);
  explicit PacketReceiver(ParseFn parse) : parse_(parse) {}

  /// Judges one datagram; on `kAccepted` it becomes `newest()`. `error`, if given, receives the
  /// parse error of a malformed one.
  Receipt offer(std::span<const std::uint8_t> datagram, PacketError* error = nullptr) {
    ++counters_.datagrams;
    const Parsed<Packet> parsed = parse_(datagram);
    if (error != nullptr) *error = parsed.error;
    if (!parsed.ok()) {
      ++counters_.malformed_total;
      ++counters_.malformed[static_cast<std::size_t>(parsed.error)];
      return Receipt::kMalformed;
    }
    const std::uint64_t seq = parsed.packet.sequence;
    if (!newest_) {
      first_seq_ = seq;
      high_seq_ = seq;
      seen_ = 1;
      unique_ = 1;
    } else if (seq > high_seq_) {
      const std::uint64_t shift = seq - high_seq_;
      seen_ = shift >= 64 ? 0 : seen_ << shift;
      seen_ |= 1;
      high_seq_ = seq;
      ++unique_;
    } else {
      const std::uint64_t back = high_seq_ - seq;
      if (back < 64 && (seen_ & (std::uint64_t{1} << back)) != 0) {
        ++counters_.duplicates;
        return Receipt::kDuplicate;
      }
      if (back < 64 && seq >= first_seq_) {
        seen_ |= std::uint64_t{1} << back;
        ++unique_;
      }
      ++counters_.out_of_order;
      update_lost();
      return Receipt::kOutOfOrder;
    }
    newest_ = parsed.packet;
    ++counters_.accepted;
    update_lost();
    return Receipt::kAccepted;
  }

  /// The newest accepted packet, if any.
  [[nodiscard]] const std::optional<Packet>& newest() const { return newest_; }
  [[nodiscard]] const ReceiveCounters& counters() const { return counters_; }

 private:
  void update_lost() { counters_.lost = (high_seq_ - first_seq_ + 1) - unique_; }

  ParseFn parse_;
  std::optional<Packet> newest_;
  ReceiveCounters counters_;
  std::uint64_t first_seq_ = 0;
  std::uint64_t high_seq_ = 0;
  std::uint64_t seen_ = 0;  // bit i: sequence high_seq_ - i was seen
  std::uint64_t unique_ = 0;
};

}  // namespace telos::hardware
