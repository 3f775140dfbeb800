#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace telos::scenarios {

/// A 64-bit hash as 16 lower-case hex digits: how scenario content hashes, sweep ids and study
/// ids are written in summaries and databases.
[[nodiscard]] inline std::string hex_id(std::uint64_t x) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(x));
  return buf;
}

}  // namespace telos::scenarios
