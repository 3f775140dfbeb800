#include "telos/hardware/ros/joy_mapping.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "telos/core/input_error.hpp"

namespace telos::hardware::ros {
namespace {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> tokens;
  const std::size_t hash = line.find('#');
  if (hash != std::string_view::npos) line = line.substr(0, hash);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) tokens.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return tokens;
}

/// One line's tokens with error reporting at a token's column.
class Line {
 public:
  Line(const std::string& source, int number, std::vector<Token> tokens)
      : source_(source), number_(number), tokens_(std::move(tokens)) {}
  [[nodiscard]] std::size_t size() const { return tokens_.size(); }
  [[noreturn]] void error(std::size_t i, const std::string& what) const {
    const int column = i < tokens_.size() ? tokens_[i].column
                       : tokens_.empty()
                           ? 1
                           : tokens_.back().column + static_cast<int>(tokens_.back().text.size());
    throw InputError(InputLocation(source_, number_, column), what);
  }
  [[nodiscard]] std::string_view text(std::size_t i) const {
    if (i >= tokens_.size()) error(i, "expected more after this");
    return tokens_[i].text;
  }
  [[nodiscard]] int index(std::size_t i, const char* what) const {
    const std::string_view t = text(i);
    int v = -1;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || v < 0 || v > 255) {
      error(i, std::string("expected ") + what + " index 0..255, got '" + std::string(t) + "'");
    }
    return v;
  }
  [[nodiscard]] double number(std::size_t i) const {
    const std::string_view t = text(i);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || !std::isfinite(v)) {
      error(i, "expected a number, got '" + std::string(t) + "'");
    }
    return v;
  }
  [[nodiscard]] bool is_number(std::size_t i) const {
    if (i >= tokens_.size()) return false;
    const std::string_view t = tokens_[i].text;
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size();
  }

 private:
  const std::string& source_;
  int number_;
  std::vector<Token> tokens_;
};

// axis SIGNAL INDEX [MIN MAX] [center C] [invert]
JoyAxis parse_axis(const Line& p) {
  JoyAxis a;
  a.index = p.index(2, "an axis");
  std::size_t i = 3;
  bool have_center = false;
  if (p.is_number(i)) {
    a.min = p.number(i);
    a.max = p.number(i + 1);
    if (!(a.min < a.max)) p.error(i + 1, "expected MAX greater than MIN");
    i += 2;
  }
  a.center = 0.5 * (a.min + a.max);
  while (i < p.size()) {
    const std::string_view word = p.text(i);
    if (word == "center") {
      a.center = p.number(i + 1);
      have_center = true;
      i += 2;
    } else if (word == "invert") {
      a.invert = true;
      ++i;
    } else {
      p.error(i, "expected 'center C' or 'invert', got '" + std::string(word) + "'");
    }
  }
  if (have_center && !(a.center > a.min && a.center < a.max)) {
    p.error(p.size() - 1, "expected the centre strictly between MIN and MAX");
  }
  return a;
}

}  // namespace

double JoyAxis::normalize(double value) const {
  if (!std::isfinite(value)) return 0.0;
  double s =
      value >= center ? (value - center) / (max - center) : (value - center) / (center - min);
  s = std::clamp(s, -1.0, 1.0);
  return invert ? -s : s;
}

JoyMapping JoyMapping::parse(std::string_view text, const std::string& source) {
  JoyMapping m;
  bool have_device = false;
  bool have_timeout = false;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line_number;
    const Line p(source, line_number, tokenize(line));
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
      std::optional<JoyAxis>* slot = signal == "x"          ? &m.x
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
      m.mode_button = p.index(2, "a button");
      if (p.size() > 3) p.error(3, "unexpected text after the button index");
    } else if (keyword == "timeout") {
      if (have_timeout) p.error(0, "a second 'timeout' line");
      m.timeout_s = p.number(1);
      if (!(m.timeout_s > 0.0)) p.error(1, "expected a timeout > 0 s");
      if (p.size() > 2) p.error(2, "unexpected text after the timeout");
      have_timeout = true;
    } else {
      p.error(0, "expected 'device', 'axis', 'button' or 'timeout', got '" + std::string(keyword) +
                     "'");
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

JoyMapping JoyMapping::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(InputLocation(path), "cannot read the joy mapping file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

int JoyMapping::max_axis_index() const {
  int m = -1;
  for (const auto* a : {&x, &y, &twist, &pressure}) {
    if (a->has_value()) m = std::max(m, (*a)->index);
  }
  return m;
}

int JoyMapping::max_button_index() const { return mode_button.value_or(-1); }

std::optional<InputSample> JoyMapping::map(std::span<const float> axes,
                                           std::span<const std::int32_t> buttons) const {
  if (static_cast<int>(axes.size()) <= max_axis_index() ||
      static_cast<int>(buttons.size()) <= max_button_index()) {
    return std::nullopt;
  }
  const auto read = [&](const std::optional<JoyAxis>& a) {
    return a ? a->normalize(axes[static_cast<std::size_t>(a->index)]) : 0.0;
  };
  InputSample s;
  s.x = read(x);
  s.y = read(y);
  s.twist = read(twist);
  s.pressure = read(pressure);
  s.mode_button = mode_button && buttons[static_cast<std::size_t>(*mode_button)] != 0;
  return s;
}

}  // namespace telos::hardware::ros
