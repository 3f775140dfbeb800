#include "telos/hardware/evdev_mapping.hpp"

#include <linux/input-event-codes.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

struct NamedCode {
  std::string_view name;
  std::uint16_t code;
};

constexpr std::array kCodes = {
    NamedCode{"ABS_X", ABS_X},
    NamedCode{"ABS_Y", ABS_Y},
    NamedCode{"ABS_Z", ABS_Z},
    NamedCode{"ABS_RX", ABS_RX},
    NamedCode{"ABS_RY", ABS_RY},
    NamedCode{"ABS_RZ", ABS_RZ},
    NamedCode{"ABS_THROTTLE", ABS_THROTTLE},
    NamedCode{"ABS_RUDDER", ABS_RUDDER},
    NamedCode{"ABS_WHEEL", ABS_WHEEL},
    NamedCode{"ABS_GAS", ABS_GAS},
    NamedCode{"ABS_BRAKE", ABS_BRAKE},
    NamedCode{"ABS_HAT0X", ABS_HAT0X},
    NamedCode{"ABS_HAT0Y", ABS_HAT0Y},
    NamedCode{"ABS_PRESSURE", ABS_PRESSURE},
    NamedCode{"ABS_MISC", ABS_MISC},
    NamedCode{"BTN_0", BTN_0},
    NamedCode{"BTN_1", BTN_1},
    NamedCode{"BTN_2", BTN_2},
    NamedCode{"BTN_3", BTN_3},
    NamedCode{"BTN_LEFT", BTN_LEFT},
    NamedCode{"BTN_RIGHT", BTN_RIGHT},
    NamedCode{"BTN_MIDDLE", BTN_MIDDLE},
    NamedCode{"BTN_TRIGGER", BTN_TRIGGER},
    NamedCode{"BTN_THUMB", BTN_THUMB},
    NamedCode{"BTN_THUMB2", BTN_THUMB2},
    NamedCode{"BTN_TOP", BTN_TOP},
    NamedCode{"BTN_TOP2", BTN_TOP2},
    NamedCode{"BTN_PINKIE", BTN_PINKIE},
    NamedCode{"BTN_BASE", BTN_BASE},
    NamedCode{"BTN_BASE2", BTN_BASE2},
    NamedCode{"BTN_SOUTH", BTN_SOUTH},
    NamedCode{"BTN_A", BTN_A},
    NamedCode{"BTN_EAST", BTN_EAST},
    NamedCode{"BTN_B", BTN_B},
    NamedCode{"BTN_NORTH", BTN_NORTH},
    NamedCode{"BTN_X", BTN_X},
    NamedCode{"BTN_WEST", BTN_WEST},
    NamedCode{"BTN_Y", BTN_Y},
    NamedCode{"BTN_TL", BTN_TL},
    NamedCode{"BTN_TR", BTN_TR},
    NamedCode{"BTN_SELECT", BTN_SELECT},
    NamedCode{"BTN_START", BTN_START},
    NamedCode{"KEY_SPACE", KEY_SPACE},
    NamedCode{"KEY_ENTER", KEY_ENTER},
};

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '#') {
      ++i;
    }
    out.push_back({line.substr(begin, i - begin), static_cast<int>(begin) + 1});
  }
  return out;
}

class LineParser {
 public:
  LineParser(const std::string& source, int line, std::vector<Token> tokens)
      : source_(source), line_(line), tokens_(std::move(tokens)) {}

  [[noreturn]] void error(std::size_t at, const std::string& what) const {
    const int col = at < tokens_.size()
                        ? tokens_[at].column
                        : (tokens_.empty() ? 1
                                           : tokens_.back().column +
                                                 static_cast<int>(tokens_.back().text.size()));
    throw InputError(InputLocation(source_, line_, col), what);
  }
  [[nodiscard]] std::size_t size() const { return tokens_.size(); }
  [[nodiscard]] std::string_view text(std::size_t at) const {
    if (at >= tokens_.size()) error(at, "unexpected end of line");
    return tokens_[at].text;
  }
  [[nodiscard]] std::int32_t integer(std::size_t at, const char* what) const {
    const std::string_view t = text(at);
    std::int64_t v = 0;
    const bool hex = t.starts_with("0x") || t.starts_with("0X");
    const char* b = t.data() + (hex ? 2 : 0);
    const auto [end, ec] = std::from_chars(b, t.data() + t.size(), v, hex ? 16 : 10);
    if (ec != std::errc{} || end != t.data() + t.size() || v < INT32_MIN || v > INT32_MAX) {
      error(at, std::string("expected ") + what + " (an integer), got '" + std::string(t) + "'");
    }
    return static_cast<std::int32_t>(v);
  }
  [[nodiscard]] std::uint16_t code(std::size_t at, std::string_view prefix) const {
    const std::string_view t = text(at);
    if (const auto c = evdev_code(t)) {
      if (!t.starts_with(prefix) && !(prefix == "BTN_" && t.starts_with("KEY_"))) {
        error(at, "expected a " + std::string(prefix) + "* code, got '" + std::string(t) + "'");
      }
      return *c;
    }
    if (!t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) != 0)) {
      const std::int32_t v = integer(at, "an event code");
      if (v < 0 || v > 0x2FF) error(at, "event code out of range 0..0x2ff");
      return static_cast<std::uint16_t>(v);
    }
    error(at, "unknown event code '" + std::string(t) + "' (expected e.g. " + std::string(prefix) +
                  "X or a number)");
  }

 private:
  const std::string& source_;
  int line_;
  std::vector<Token> tokens_;
};

AxisMapping parse_axis(const LineParser& p) {
  AxisMapping a;
  a.code = p.code(2, "ABS_");
  a.min = p.integer(3, "the axis minimum");
  a.max = p.integer(4, "the axis maximum");
  if (a.min >= a.max) p.error(4, "expected max > min");
  a.center = 0.5 * (static_cast<double>(a.min) + static_cast<double>(a.max));
  for (std::size_t i = 5; i < p.size(); ++i) {
    if (p.text(i) == "invert") {
      a.invert = true;
    } else if (p.text(i) == "center") {
      a.center = p.integer(i + 1, "the axis centre");
      if (!(a.center > a.min && a.center < a.max)) {
        p.error(i + 1, "expected min < center < max");
      }
      ++i;
    } else {
      p.error(i, "expected 'invert' or 'center N', got '" + std::string(p.text(i)) + "'");
    }
  }
  return a;
}

}  // namespace

double AxisMapping::normalize(std::int32_t value) const {
  const double v = static_cast<double>(value);
  double s = v >= center ? (v - center) / (static_cast<double>(max) - center)
                         : (v - center) / (center - static_cast<double>(min));
  s = std::clamp(s, -1.0, 1.0);
  return invert ? -s : s;
}

std::optional<std::uint16_t> evdev_code(std::string_view name) {
  for (const NamedCode& c : kCodes) {
    if (c.name == name) return c.code;
  }
  return std::nullopt;
}

EvdevMapping EvdevMapping::parse(std::string_view text, const std::string& source) {
  EvdevMapping m;
  bool have_device = false;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_number;
    const LineParser p(source, line_number, tokenize(line));
    if (p.size() == 0) continue;
    const std::string_view keyword = p.text(0);
    if (keyword == "device") {
      if (have_device) p.error(0, "a second 'device' line");
      if (p.text(1) == "joystick") {
        m.kind = InputDeviceKind::kJoystick;
      } else if (p.text(1) == "sip-n-puff") {
        m.kind = InputDeviceKind::kSipAndPuff;
      } else {
        p.error(1, "expected 'joystick' or 'sip-n-puff', got '" + std::string(p.text(1)) + "'");
      }
      if (p.size() > 2) p.error(2, "unexpected text after the device kind");
      have_device = true;
    } else if (keyword == "axis") {
      const std::string_view signal = p.text(1);
      std::optional<AxisMapping>* slot = signal == "x"          ? &m.x
                                         : signal == "y"        ? &m.y
                                         : signal == "twist"    ? &m.twist
                                         : signal == "pressure" ? &m.pressure
                                                                : nullptr;
      if (slot == nullptr) {
        p.error(1, "expected axis x, y, twist or pressure, got '" + std::string(signal) + "'");
      }
      if (slot->has_value()) p.error(1, "axis '" + std::string(signal) + "' mapped twice");
      *slot = parse_axis(p);
    } else if (keyword == "button") {
      if (p.text(1) != "mode") {
        p.error(1, "expected button mode, got '" + std::string(p.text(1)) + "'");
      }
      if (m.mode_button) p.error(1, "button 'mode' mapped twice");
      m.mode_button = p.code(2, "BTN_");
      if (p.size() > 3) p.error(3, "unexpected text after the button code");
    } else {
      p.error(0, "expected 'device', 'axis' or 'button', got '" + std::string(keyword) + "'");
    }
  }
  const InputLocation end(source, line_number);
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
  return m;
}

EvdevMapping EvdevMapping::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation(path), "cannot read the evdev mapping file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

}  // namespace telos::hardware
