#include "telos/core/input_error.hpp"

#include <utility>

namespace telos {

std::string format_location(const InputLocation& where) {
  std::string out = where.file;
  if (where.line) {
    out += ":" + std::to_string(*where.line);
    if (where.column) out += ":" + std::to_string(*where.column);
  }
  if (where.tick) {
    if (!out.empty()) out += ": ";
    out += "tick " + std::to_string(*where.tick);
  }
  return out;
}

namespace {
std::string with_location(const InputLocation& where, const std::string& message) {
  const std::string loc = format_location(where);
  return loc.empty() ? message : loc + ": " + message;
}
}  // namespace

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(with_location(where, message)),
      where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

}  // namespace telos
