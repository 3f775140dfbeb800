// The fuzz property over a fixed, seeded corpus of mutated packets, so that the default suite
// covers what the libFuzzer target explores.
#include <gtest/gtest.h>

#include <vector>

#include "packet_fuzz_check.hpp"
#include "telos/core/random_stream.hpp"

namespace telos::hardware {
namespace {

std::vector<std::uint8_t> mutate(std::vector<std::uint8_t> b, RandomStream& rng) {
  const std::uint64_t kind = rng.below(5);
  const auto at = [&] { return b.empty() ? 0 : static_cast<std::size_t>(rng.below(b.size())); };
  if (kind == 0 && !b.empty()) {
    b[at()] ^= static_cast<std::uint8_t>(1U << rng.below(8));  // one bit
  } else if (kind == 1 && !b.empty()) {
    b[at()] = static_cast<std::uint8_t>(rng.below(256));  // one byte
  } else if (kind == 2) {
    b.resize(static_cast<std::size_t>(rng.below(b.size() + 1)));  // truncated
  } else if (kind == 3) {
    const auto n = rng.below(8) + 1;
    for (std::uint64_t i = 0; i < n; ++i) b.push_back(static_cast<std::uint8_t>(rng.below(256)));
  } else if (!b.empty()) {
    const std::size_t a = at();
    const std::size_t c = at();
    std::swap(b[a], b[c]);
  }
  return b;
}

TEST(PacketMutation, TwentyThousandMutantsKeepTheFuzzProperty) {
  RandomStream rng(20261213);
  CommandPacket c;
  c.sequence = 5;
  c.velocity = {0.1, 0.2, 0, 0, 0, 0};
  StatePacket s;
  s.sequence = 9;
  const CommandBytes cb = encode_command(c);
  const StateBytes sb = encode_state(s);
  const std::vector<std::vector<std::uint8_t>> seeds = {{cb.begin(), cb.end()},
                                                        {sb.begin(), sb.end()}};
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    auto b = seeds[static_cast<std::size_t>(i % 2)];
    const int rounds = 1 + static_cast<int>(rng.below(3));
    for (int r = 0; r < rounds; ++r) b = mutate(std::move(b), rng);
    fuzz::check_with_resigned(b);  // aborts on a violation
    accepted += parse_command(b).ok() || parse_state(b).ok() ? 1 : 0;
  }
  // Only mutations that change nothing (a swap of equal bytes, a byte set to its own value)
  // survive the CRC; they are a small fraction.
  EXPECT_LT(accepted, 20000 / 10);
  EXPECT_GT(accepted, 0) << "the check also ran on accepted packets";
}

}  // namespace
}  // namespace telos::hardware
