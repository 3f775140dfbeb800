#pragma once
/// @file Internal invariants. A failed check is a bug in telos, not bad input: it aborts with a
/// message naming the condition and the source line. Bad input throws `telos::InputError`.

#include <source_location>

namespace telos::detail {
[[noreturn]] void check_failed(const char* condition, const char* message,
                               std::source_location where);
}  // namespace telos::detail

/// Aborts with a message when `condition` is false. Always on, also in release builds.
#define TELOS_CHECK(condition, message)                                                    \
  do {                                                                                     \
    if (!(condition)) [[unlikely]] {                                                       \
      ::telos::detail::check_failed(#condition, message, std::source_location::current()); \
    }                                                                                      \
  } while (false)
