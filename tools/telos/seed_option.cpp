#include "telos/seed_option.hpp"

#include <string>

namespace telos::cli {

std::optional<std::uint64_t> parse_seed(std::string_view text) {
  if (text.empty()) return std::nullopt;
  std::uint64_t value = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (kMaxSeed - digit) / 10) return std::nullopt;  // value * 10 + digit overflows
    value = value * 10 + digit;
  }
  return value;
}

CLI::Validator seed_check() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        if (parse_seed(text)) return {};
        return "expected a seed: an integer in [0, 18446744073709551615], got '" + text + "'";
      },
      "SEED", "seed");
}

}  // namespace telos::cli
