#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace telos {

/// Where a piece of bad input came from. Every field is optional; the message names what is set.
struct InputLocation {
  InputLocation() = default;
  InputLocation(std::string file_or_source, std::optional<int> line_number = std::nullopt,
                std::optional<int> column_number = std::nullopt,
                std::optional<std::int64_t> at_tick = std::nullopt)
      : file(std::move(file_or_source)), line(line_number), column(column_number), tick(at_tick) {}

  std::string file;                  ///< file path, or a device / stream name
  std::optional<int> line;           ///< 1-based
  std::optional<int> column;         ///< 1-based
  std::optional<std::int64_t> tick;  ///< kernel tick at which the input was read
};

/// Bad input from a user: a scenario file, a CLI argument, a log row, a device signal or a packet.
/// `what()` reads `file:line:column: message` (or `file: tick T: message`) on one line.
class InputError : public std::runtime_error {
 public:
  InputError(InputLocation where, const std::string& message);
  explicit InputError(const std::string& message);

  [[nodiscard]] const InputLocation& where() const { return where_; }
  /// The message without the location prefix.
  [[nodiscard]] const std::string& message() const { return message_; }

 private:
  InputLocation where_;
  std::string message_;
};

/// Formats a location as `file:line:column` (the parts that are set), or "" when nothing is set.
[[nodiscard]] std::string format_location(const InputLocation& where);

}  // namespace telos
