#include "telos/scenarios/name_rule.hpp"

#include <cstdio>

namespace telos::scenarios {

namespace {

bool name_character(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '-';
}

// `text` with every byte outside printable ASCII as \xNN, at most 80 characters of it.
std::string printable(std::string_view text) {
  std::string out;
  for (const char c : text.substr(0, 80)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", byte);
      out += hex;
    }
  }
  if (text.size() > 80) out += "...";
  return out;
}

}  // namespace

std::optional<std::string> name_problem(std::string_view name) {
  bool ok = !name.empty() && name.size() <= kMaxNameLength && name.front() != '.';
  for (const char c : name) ok = ok && name_character(c);
  if (ok) return std::nullopt;
  return "expected a name of 1 to " + std::to_string(kMaxNameLength) +
         " characters from A-Z a-z 0-9 _ . - not starting with '.', got '" + printable(name) + "'";
}

std::string read_name(const YamlNode& node) {
  std::string name = node.as_string();
  if (const auto problem = name_problem(name)) node.fail(*problem);
  return name;
}

}  // namespace telos::scenarios
