#include "telos/scenarios/sweep_shard.hpp"

#include <charconv>
#include <string>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {

namespace {

bool parse_whole(std::string_view text, std::size_t& out) {
  if (text.empty()) return false;
  const auto* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, out);
  return ec == std::errc() && ptr == end;
}

}  // namespace

SweepShard parse_shard(std::string_view text, std::string_view source) {
  const auto fail = [&] {
    throw InputError({std::string(source)}, "expected K/N with whole numbers 1 <= K <= N, got '" +
                                                std::string(text) + "'");
  };
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) fail();
  SweepShard shard;
  if (!parse_whole(text.substr(0, slash), shard.index) ||
      !parse_whole(text.substr(slash + 1), shard.count)) {
    fail();
  }
  if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) fail();
  return shard;
}

}  // namespace telos::scenarios
