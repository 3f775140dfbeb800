#pragma once
// Range checks of raw device channels and number formatting for messages, shared by the area.

#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

#include "telos/core/format_double.hpp"
#include "telos/core/input_error.hpp"

namespace telos::models::detail {

/// Numbers in the area's messages: the shortest round-trip form ("0.7", "nan", "-inf").
using telos::format_double;

/// Throws `InputError` at (`device`, `tick`) unless `value` is finite and in [−1, 1].
inline void check_raw_channel(double value, std::string_view device, std::string_view channel,
                              std::int64_t tick) {
  if (std::isfinite(value) && value >= -1.0 && value <= 1.0) [[likely]] {
    return;
  }
  throw InputError(
      InputLocation(std::string(device), std::nullopt, std::nullopt, tick),
      std::string(channel) + " = " + format_double(value) + ": expected a finite value in [-1, 1]");
}

}  // namespace telos::models::detail
