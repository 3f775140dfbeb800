#include "telos/hardware/ros/joy_mapping.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "telos/core/input_error.hpp"
#include "telos/hardware/mapping_line.hpp"

namespace telos::hardware::ros {
namespace {

// A 0-based axis or button index of a sensor_msgs/Joy message.
int parse_index(const MappingLine& p, std::size_t at, const char* what) {
  const std::string_view t = p.text(at);
  int v = -1;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec != std::errc() || end != t.data() + t.size() || v < 0 || v > 255) {
    p.error(at, std::string("expected ") + what + " index 0..255, got '" + std::string(t) + "'");
  }
  return v;
}

// axis SIGNAL INDEX [MIN MAX] [center C] [invert]
JoyAxis parse_axis(const MappingLine& p) {
  JoyAxis a;
  a.index = parse_index(p, 2, "an axis");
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
  const auto parse_button = [](const MappingLine& p) {
    const int index = parse_index(p, 2, "a button");
    p.expect_end(2, "the button index");
    return index;
  };
  const int last_line = for_each_mapping_line(text, source, [&](const MappingLine& p) {
    if (parse_mapping_statement(m, p, &have_device, parse_axis, parse_button)) return;
    const std::string_view keyword = p.text(0);
    if (keyword == "timeout") {
      if (have_timeout) p.error(0, "a second 'timeout' line");
      m.timeout_s = p.number(1);
      if (!(m.timeout_s > 0.0)) p.error(1, "expected a timeout > 0 s");
      p.expect_end(1, "the timeout");
      have_timeout = true;
    } else {
      p.error(0, "expected 'device', 'axis', 'button' or 'timeout', got '" + std::string(keyword) +
                     "'");
    }
  });
  check_mapped_signals(m, have_device, InputLocation(source, last_line));
  return m;
}

JoyMapping JoyMapping::load(const std::string& path) {
  return parse(read_mapping_file(path, "joy mapping file"), path);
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
