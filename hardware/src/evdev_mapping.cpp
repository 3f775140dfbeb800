#include "telos/hardware/evdev_mapping.hpp"

#include <linux/input-event-codes.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>

#include "telos/core/input_error.hpp"
#include "telos/hardware/mapping_line.hpp"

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

// An event code by name (ABS_X, BTN_TRIGGER, …) or number; `prefix` is the kind expected.
std::uint16_t parse_code(const MappingLine& p, std::size_t at, std::string_view prefix) {
  const std::string_view t = p.text(at);
  if (const auto c = evdev_code(t)) {
    if (!t.starts_with(prefix) && !(prefix == "BTN_" && t.starts_with("KEY_"))) {
      p.error(at, "expected a " + std::string(prefix) + "* code, got '" + std::string(t) + "'");
    }
    return *c;
  }
  if (!t.empty() && (std::isdigit(static_cast<unsigned char>(t[0])) != 0)) {
    const std::int32_t v = p.integer(at, "an event code");
    if (v < 0 || v > 0x2FF) p.error(at, "event code out of range 0..0x2ff");
    return static_cast<std::uint16_t>(v);
  }
  p.error(at, "unknown event code '" + std::string(t) + "' (expected e.g. " + std::string(prefix) +
                  "X or a number)");
}

AxisMapping parse_axis(const MappingLine& p) {
  AxisMapping a;
  a.code = parse_code(p, 2, "ABS_");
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
  const auto parse_button = [](const MappingLine& p) {
    const auto code = parse_code(p, 2, "BTN_");
    p.expect_end(2, "the button code");
    return code;
  };
  const int last_line = for_each_mapping_line(text, source, [&](const MappingLine& p) {
    if (!parse_mapping_statement(m, p, &have_device, parse_axis, parse_button)) {
      p.error(0, "expected 'device', 'axis' or 'button', got '" + std::string(p.text(0)) + "'");
    }
  });
  check_mapped_signals(m, have_device, InputLocation(source, last_line));
  return m;
}

EvdevMapping EvdevMapping::load(const std::string& path) {
  return parse(read_mapping_file(path, "evdev mapping file"), path);
}

}  // namespace telos::hardware
