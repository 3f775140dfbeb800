#pragma once
// Range checks of raw device channels and number formatting for messages, shared by the area.

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "telos/core/input_error.hpp"

namespace telos::models::detail {

/// A number for an error message: shortest round-trip form ("0.7", "nan", "-inf").
inline std::string format_number(double value) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  return ec == std::errc() ? std::string(buf.data(), end) : std::to_string(value);
}

/// Throws `InputError` at (`device`, `tick`) unless `value` is finite and in [−1, 1].
inline void check_raw_channel(double value, std::string_view device, std::string_view channel,
                              std::int64_t tick) {
  if (std::isfinite(value) && value >= -1.0 && value <= 1.0) [[likely]] {
    return;
  }
  throw InputError(
      InputLocation(std::string(device), std::nullopt, std::nullopt, tick),
      std::string(channel) + " = " + format_number(value) + ": expected a finite value in [-1, 1]");
}

}  // namespace telos::models::detail
