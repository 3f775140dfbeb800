#pragma once
// The one rule for `--seed N` in every command: a decimal integer in [0, 2^64 - 1], digits only.
// CLI11 alone reads "-1" and "18446744073709551616" as 18446744073709551615.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string_view>

namespace telos::cli {

/// The largest seed, 2^64 - 1.
inline constexpr std::uint64_t kMaxSeed = UINT64_MAX;

/// `text` as a seed: one or more decimal digits whose value is at most `kMaxSeed`; nothing
/// for a sign, a space, any other character, an empty text, or a value past `kMaxSeed`.
[[nodiscard]] std::optional<std::uint64_t> parse_seed(std::string_view text);

/// A CLI11 check for a `--seed` option: rejects what `parse_seed` rejects, saying why.
[[nodiscard]] CLI::Validator seed_check();

}  // namespace telos::cli
