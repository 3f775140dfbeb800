#include "telos/core/input_error.hpp"

#include <utility>

namespace telos {

std::string format_location(const InputLocation& where) {
  // Appended piece by piece: GCC 12 at -O3 warns falsely (-Wrestrict) on `s += "x" + y`.
  std::string out = where.file;
  if (where.line) {
    out.push_back(':');
    out.append(std::to_string(*where.line));
    if (where.column) {
      out.push_back(':');
      out.append(std::to_string(*where.column));
    }
  }
  if (where.tick) {
    if (!out.empty()) out.append(": ");
    out.append("tick ");
    out.append(std::to_string(*where.tick));
  }
  return out;
}

namespace {
std::string with_location(const InputLocation& where, const std::string& message) {
  std::string out = format_location(where);
  if (out.empty()) return message;
  out.append(": ");
  out.append(message);
  return out;
}
}  // namespace

InputError::InputError(InputLocation where, const std::string& message)
    : std::runtime_error(with_location(where, message)),
      where_(std::move(where)),
      message_(message) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(message), message_(message) {}

}  // namespace telos
