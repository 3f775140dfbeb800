#include "telos/hardware/fault_injector.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <set>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/hardware/packet_receiver.hpp"

namespace telos::hardware {
namespace {

constexpr std::int64_t kMs = 1'000'000;

StateBytes state(std::uint32_t seq) {
  StatePacket s;
  s.sequence = seq;
  return encode_state(s);
}

// Sends `n` packets, one per 10 ms, through the injector into a receiver; returns the receiver.
// `valid`, if given, collects the sequence numbers that arrived intact.
PacketReceiver<StatePacket> pipe_through(FaultInjector& f, int n,
                                         std::set<std::uint32_t>* valid = nullptr,
                                         std::uint32_t* first_valid = nullptr) {
  PacketReceiver<StatePacket> r(&parse_state);
  const auto deliver = [&](std::span<const std::uint8_t> d) {
    r.offer(d);
    const auto p = parse_state(d);
    if (valid != nullptr && p.ok()) valid->insert(p.packet.sequence);
    if (first_valid != nullptr && p.ok() && *first_valid == 0) *first_valid = p.packet.sequence;
  };
  std::int64_t now = 0;
  for (int i = 1; i <= n; ++i) {
    f.push(state(static_cast<std::uint32_t>(i)), now);
    f.deliver_due(now, deliver);
    now += 10 * kMs;
  }
  f.deliver_due(now + 100'000 * kMs, deliver);
  return r;
}

TEST(FaultInjector, WithoutFaultsItIsAWire) {
  FaultInjector f({}, RandomStream(1));
  const auto r = pipe_through(f, 100);
  EXPECT_EQ(r.counters().accepted, 100U);
  EXPECT_EQ(f.counters().delivered, 100U);
  EXPECT_FALSE(f.active());
}

TEST(FaultInjector, LatencyDelaysInOrder) {
  FaultInjector f({.latency_s = 0.05, .jitter_s = 0.02}, RandomStream(3));
  std::vector<std::uint32_t> got;
  const auto deliver = [&](std::span<const std::uint8_t> d) {
    got.push_back(parse_state(d).packet.sequence);
  };
  f.push(state(1), 0);
  f.deliver_due(29 * kMs, deliver);
  EXPECT_TRUE(got.empty()) << "at least 50 − 20 = 30 ms late";
  for (std::uint32_t i = 2; i <= 50; ++i) f.push(state(i), i * kMs);
  f.deliver_due(1000 * kMs, deliver);
  ASSERT_EQ(got.size(), 50U);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], i + 1) << "jitter keeps order";
}

TEST(FaultInjector, SameSeedSameFates) {
  const FaultOptions o{.loss = 0.2, .duplicate = 0.1, .reorder = 0.1, .corrupt = 0.1};
  FaultInjector a(o, RandomStream(42));
  FaultInjector b(o, RandomStream(42));
  const auto ra = pipe_through(a, 500);
  const auto rb = pipe_through(b, 500);
  EXPECT_EQ(ra.counters(), rb.counters());
  FaultInjector c(o, RandomStream(43));
  EXPECT_NE(pipe_through(c, 500).counters(), ra.counters());
}

TEST(FaultInjector, RejectsImpossibleOptions) {
  EXPECT_THROW(FaultInjector({.loss = 1.5}, RandomStream(1)), InputError);
  EXPECT_THROW(FaultInjector({.duplicate = 0.6, .reorder = 0.6}, RandomStream(1)), InputError);
  EXPECT_THROW(FaultInjector({.latency_s = -1}, RandomStream(1)), InputError);
}

RC_GTEST_PROP(FaultInjectorProperty, ReceiverCountsMatchWhatWasInjected, ()) {
  const FaultOptions o{.loss = *rc::gen::inRange(0, 60) * 0.01,
                       .duplicate = *rc::gen::inRange(0, 30) * 0.01,
                       .reorder = *rc::gen::inRange(0, 30) * 0.01,
                       .corrupt = *rc::gen::inRange(0, 30) * 0.01};
  FaultInjector f(o, RandomStream(*rc::gen::arbitrary<std::uint64_t>()));
  const int n = *rc::gen::inRange(1, 400);
  std::set<std::uint32_t> valid;
  std::uint32_t first = 0;
  const auto r = pipe_through(f, n, &valid, &first);
  const FaultCounters& in = f.counters();
  const ReceiveCounters& out = r.counters();
  RC_ASSERT(in.offered == static_cast<std::uint64_t>(n));
  RC_ASSERT(out.duplicates == in.duplicated);
  RC_ASSERT(out.out_of_order == in.reordered);
  RC_ASSERT(out.malformed_total == in.corrupted);
  // Every packet not delivered intact was lost, corrupted, or is the last one held back.
  RC_ASSERT(static_cast<std::uint64_t>(n) - valid.size() ==
            in.lost + in.corrupted + (f.pending() > 0 ? 1 : 0));
  // The receiver sees exactly the gaps between the first intact packet to arrive and the
  // newest (one held back before the first arrival is merely late to it).
  if (!valid.empty()) {
    const auto from = valid.lower_bound(first);
    const auto seen = static_cast<std::uint64_t>(std::distance(from, valid.end()));
    RC_ASSERT(out.lost == (*valid.rbegin() - first + 1) - seen);
  }
}

}  // namespace
}  // namespace telos::hardware
