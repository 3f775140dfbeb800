#include "telos/hardware/packet_receiver.hpp"

#include <gtest/gtest.h>

namespace telos::hardware {
namespace {

StateBytes state(std::uint32_t seq) {
  StatePacket s;
  s.sequence = seq;
  return encode_state(s);
}

TEST(PacketReceiver, AcceptsOnlyPacketsThatMoveTheSequenceForward) {
  PacketReceiver<StatePacket> r(&parse_state);
  // Arrivals 1 2 2 5 3 4 9 → 1, 2, 5, 9 accepted; the second 2 a duplicate; 3 and 4 late;
  // 6, 7, 8 never seen: lost 3.
  EXPECT_EQ(r.offer(state(1)), Receipt::kAccepted);
  EXPECT_EQ(r.offer(state(2)), Receipt::kAccepted);
  EXPECT_EQ(r.offer(state(2)), Receipt::kDuplicate);
  EXPECT_EQ(r.offer(state(5)), Receipt::kAccepted);
  EXPECT_EQ(r.offer(state(3)), Receipt::kOutOfOrder);
  EXPECT_EQ(r.offer(state(4)), Receipt::kOutOfOrder);
  EXPECT_EQ(r.offer(state(3)), Receipt::kDuplicate) << "a late one seen twice is a duplicate";
  EXPECT_EQ(r.offer(state(9)), Receipt::kAccepted);
  const ReceiveCounters& c = r.counters();
  EXPECT_EQ(c.datagrams, 8U);
  EXPECT_EQ(c.accepted, 4U);
  EXPECT_EQ(c.duplicates, 2U);
  EXPECT_EQ(c.out_of_order, 2U);
  EXPECT_EQ(c.lost, 3U);
  EXPECT_EQ(r.newest()->sequence, 9U);
}

TEST(PacketReceiver, CountsMalformedByReasonAndKeepsTheNewestValid) {
  PacketReceiver<StatePacket> r(&parse_state);
  r.offer(state(4));
  StateBytes bad = state(5);
  bad[50] ^= 1;
  PacketError e = PacketError::kNone;
  EXPECT_EQ(r.offer(bad, &e), Receipt::kMalformed);
  EXPECT_EQ(e, PacketError::kBadChecksum);
  EXPECT_EQ(r.offer(std::span<const std::uint8_t>(bad.data(), 3)), Receipt::kMalformed);
  EXPECT_EQ(r.counters().malformed_total, 2U);
  EXPECT_EQ(r.counters().malformed[static_cast<int>(PacketError::kBadChecksum)], 1U);
  EXPECT_EQ(r.counters().malformed[static_cast<int>(PacketError::kTooShort)], 1U);
  EXPECT_EQ(r.newest()->sequence, 4U);
}

TEST(PacketReceiver, AFarJumpCountsTheGapAsLost) {
  PacketReceiver<StatePacket> r(&parse_state);
  r.offer(state(10));
  r.offer(state(210));  // 11..209 missing: 199
  EXPECT_EQ(r.counters().lost, 199U);
  EXPECT_EQ(r.offer(state(20)), Receipt::kOutOfOrder) << "beyond the 64-packet window";
  EXPECT_EQ(r.counters().lost, 199U) << "too old to tell; not counted as found";
}

}  // namespace
}  // namespace telos::hardware
