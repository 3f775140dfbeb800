#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "telos/core/input_error.hpp"
#include "telos/hardware/evdev_mapping.hpp"

namespace telos::hardware {

/// One line of an input-device mapping file (evdev mappings, /joy mappings): its words, split
/// at blanks after any '#' comment, each with its 1-based column. Every accessor that finds a
/// word missing or malformed throws `telos::InputError` at "source:line:column".
class MappingLine {
 public:
  /// @pre `source` outlives the line.
  MappingLine(const std::string& source, int number, std::string_view text);

  /// The number of words (0 for a blank or comment-only line).
  [[nodiscard]] std::size_t size() const { return words_.size(); }
  /// Word i. Throws when the line has fewer words.
  [[nodiscard]] std::string_view text(std::size_t i) const;
  /// Word i as a finite number.
  [[nodiscard]] double number(std::size_t i) const;
  /// Whether word i exists and reads as a number.
  [[nodiscard]] bool is_number(std::size_t i) const;
  /// Word i as a decimal or 0x-hexadecimal 32-bit integer; `what` names it in the error.
  [[nodiscard]] std::int32_t integer(std::size_t i, const char* what) const;
  /// Throws "source:line:column: what" at word i's column (past the end: after the last word).
  [[noreturn]] void error(std::size_t i, const std::string& what) const;
  /// Throws when the line has a word past index `last`; `after` names what it follows.
  void expect_end(std::size_t last, std::string_view after) const;

 private:
  struct Word {
    std::string_view text;
    int column = 0;  // 1-based
  };
  const std::string& source_;
  int number_;
  std::vector<Word> words_;
};

/// Calls `f(const MappingLine&)` for every line of `text` that has words, and returns the number
/// of the last line (for errors about the file as a whole). Whatever `f` throws propagates.
template <class F>
int for_each_mapping_line(std::string_view text, const std::string& source, F&& f) {
  int number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++number;
    const MappingLine words(source, number, line);
    if (words.size() > 0) f(words);
  }
  return number;
}

/// The kind of a "device joystick" / "device sip-n-puff" line.
[[nodiscard]] InputDeviceKind parse_device_line(const MappingLine& line);

/// The whole text of a mapping file. Throws `telos::InputError` "path: cannot read the `what`".
[[nodiscard]] std::string read_mapping_file(const std::string& path, std::string_view what);

/// The slot of the axis a line "axis SIGNAL …" names in a mapping with optional members x, y,
/// twist and pressure. Throws at word 1 for an unknown signal or one mapped twice.
template <class Mapping>
auto& axis_slot(Mapping& m, const MappingLine& line) {
  const std::string_view signal = line.text(1);
  decltype(&m.x) slot = signal == "x"          ? &m.x
                        : signal == "y"        ? &m.y
                        : signal == "twist"    ? &m.twist
                        : signal == "pressure" ? &m.pressure
                                               : nullptr;
  if (slot == nullptr) {
    line.error(1, "expected axis x, y, twist or pressure, got '" + std::string(signal) + "'");
  }
  if (slot->has_value()) line.error(1, "axis '" + std::string(signal) + "' mapped twice");
  return *slot;
}

/// Parses the statements every mapping file has into `m` (with optional members kind, x, y,
/// twist, pressure and mode_button): `device joystick|sip-n-puff` (once: `*have_device`),
/// `axis SIGNAL …` (its slot by `axis_slot`, its value by `parse_axis(line)`) and
/// `button mode CODE` (once; `parse_button(line)` reads the code at word 2 and the line's end).
/// Returns false, reading nothing, for a line that starts with another keyword: the caller's own
/// statements. Throws at the offending word as `MappingLine` does.
template <class Mapping, class ParseAxis, class ParseButton>
bool parse_mapping_statement(Mapping& m, const MappingLine& line, bool* have_device,
                             ParseAxis&& parse_axis, ParseButton&& parse_button) {
  const std::string_view keyword = line.text(0);
  if (keyword == "device") {
    if (*have_device) line.error(0, "a second 'device' line");
    m.kind = parse_device_line(line);
    *have_device = true;
  } else if (keyword == "axis") {
    axis_slot(m, line) = parse_axis(line);
  } else if (keyword == "button") {
    if (line.text(1) != "mode") {
      line.error(1, "expected button mode, got '" + std::string(line.text(1)) + "'");
    }
    if (m.mode_button) line.error(1, "button 'mode' mapped twice");
    m.mode_button = parse_button(line);
  } else {
    return false;
  }
  return true;
}

/// Checks that a parsed mapping maps what its device needs: a joystick x, y, twist and the mode
/// button and no pressure; a sip-n-puff the pressure axis only. Throws at `end` (the file's
/// last line) otherwise, or when the file had no device line.
template <class Mapping>
void check_mapped_signals(const Mapping& m, bool have_device, const InputLocation& end) {
  if (!have_device) throw InputError(end, "missing 'device joystick' or 'device sip-n-puff'");
  if (m.kind == InputDeviceKind::kJoystick) {
    if (!m.x || !m.y || !m.twist || !m.mode_button) {
      throw InputError(end, "a joystick needs axis x, axis y, axis twist and button mode");
    }
    if (m.pressure) throw InputError(end, "a joystick has no pressure axis");
  } else {
    if (!m.pressure) throw InputError(end, "a sip-n-puff needs axis pressure");
    if (m.x || m.y || m.twist || m.mode_button) {
      throw InputError(end, "a sip-n-puff has only the pressure axis");
    }
  }
}

}  // namespace telos::hardware
