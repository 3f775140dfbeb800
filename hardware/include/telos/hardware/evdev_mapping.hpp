#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace telos::hardware {

/// Which of the devices of docs/operator.md the input is.
enum class InputDeviceKind : std::uint8_t { kJoystick, kSipAndPuff };

/// One evdev absolute axis mapped to a signal in [−1, 1]: `min` → −1, `center` → 0, `max` → +1,
/// linear on each side of the centre, clamped; `invert` flips the sign.
struct AxisMapping {
  std::uint16_t code = 0;  ///< ABS_* code
  std::int32_t min = -32768;
  std::int32_t max = 32767;
  double center = -0.5;  ///< default: the midpoint of [min, max]
  bool invert = false;
  /// The signal for raw value `value`.
  [[nodiscard]] double normalize(std::int32_t value) const;
};

/// How a device's axes and buttons become raw signals (docs/operator.md). Parsed from a text file
/// (format in docs/hardware.md):
///
///     # comment
///     device joystick                      # or: device sip-n-puff
///     axis x      ABS_X  -32768 32767
///     axis y      ABS_Y  -32768 32767 invert
///     axis twist  ABS_RZ 0 255 center 128
///     button mode BTN_TRIGGER
///
/// A joystick needs axes x, y, twist and button mode; a Sip-N-Puff needs axis pressure. Codes are
/// ABS_*/BTN_*/KEY_* names from linux/input-event-codes.h, or numbers (decimal or 0x hex).
struct EvdevMapping {
  InputDeviceKind kind = InputDeviceKind::kJoystick;
  std::optional<AxisMapping> x, y, twist, pressure;
  std::optional<std::uint16_t> mode_button;  ///< EV_KEY code

  /// Parses mapping text; `source` names it in errors. Throws `telos::InputError` with
  /// `source:line:column` and what was expected.
  [[nodiscard]] static EvdevMapping parse(std::string_view text, const std::string& source);
  /// Reads and parses a mapping file. Throws `telos::InputError` if unreadable or invalid.
  [[nodiscard]] static EvdevMapping load(const std::string& path);
};

/// The code of an event name such as "ABS_X" or "BTN_TRIGGER", or nothing.
[[nodiscard]] std::optional<std::uint16_t> evdev_code(std::string_view name);

}  // namespace telos::hardware
