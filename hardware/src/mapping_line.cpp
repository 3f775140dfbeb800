#include "telos/hardware/mapping_line.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace telos::hardware {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

}  // namespace

MappingLine::MappingLine(const std::string& source, int number, std::string_view text)
    : source_(source), number_(number) {
  const std::size_t hash = text.find('#');
  if (hash != std::string_view::npos) text = text.substr(0, hash);
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && blank(text[i])) ++i;
    const std::size_t begin = i;
    while (i < text.size() && !blank(text[i])) ++i;
    if (i > begin) words_.push_back({text.substr(begin, i - begin), static_cast<int>(begin) + 1});
  }
}

void MappingLine::error(std::size_t i, const std::string& what) const {
  const int column = i < words_.size() ? words_[i].column
                     : words_.empty()
                         ? 1
                         : words_.back().column + static_cast<int>(words_.back().text.size());
  throw InputError(InputLocation(source_, number_, column), what);
}

std::string_view MappingLine::text(std::size_t i) const {
  if (i >= words_.size()) error(i, "unexpected end of line");
  return words_[i].text;
}

double MappingLine::number(std::size_t i) const {
  const std::string_view t = text(i);
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) {
    error(i, "expected a number, got '" + std::string(t) + "'");
  }
  return v;
}

bool MappingLine::is_number(std::size_t i) const {
  if (i >= words_.size()) return false;
  const std::string_view t = words_[i].text;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && end == t.data() + t.size();
}

std::int32_t MappingLine::integer(std::size_t i, const char* what) const {
  const std::string_view t = text(i);
  std::int64_t v = 0;
  const bool hex = t.starts_with("0x") || t.starts_with("0X");
  const char* begin = t.data() + (hex ? 2 : 0);
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), v, hex ? 16 : 10);
  if (ec != std::errc{} || end != t.data() + t.size() || v < INT32_MIN || v > INT32_MAX) {
    error(i, std::string("expected ") + what + " (an integer), got '" + std::string(t) + "'");
  }
  return static_cast<std::int32_t>(v);
}

void MappingLine::expect_end(std::size_t last, std::string_view after) const {
  if (size() > last + 1) error(last + 1, "unexpected text after " + std::string(after));
}

InputDeviceKind parse_device_line(const MappingLine& line) {
  InputDeviceKind kind = InputDeviceKind::kJoystick;
  if (line.text(1) == "joystick") {
    kind = InputDeviceKind::kJoystick;
  } else if (line.text(1) == "sip-n-puff") {
    kind = InputDeviceKind::kSipAndPuff;
  } else {
    line.error(1, "expected 'joystick' or 'sip-n-puff', got '" + std::string(line.text(1)) + "'");
  }
  line.expect_end(1, "the device kind");
  return kind;
}

std::string read_mapping_file(const std::string& path, std::string_view what) {
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation(path), "cannot read the " + std::string(what));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace telos::hardware
