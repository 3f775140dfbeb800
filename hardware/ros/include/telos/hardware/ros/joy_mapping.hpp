#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "telos/hardware/input_sample.hpp"
#include "telos/hardware/evdev_mapping.hpp"

namespace telos::hardware::ros {

/// One `sensor_msgs/Joy` axis mapped to a signal in [−1, 1]: `min` → −1, `center` → 0, `max` →
/// +1, linear on each side of the centre, clamped; `invert` flips the sign. joy_node already
/// scales axes to [−1, 1], so the defaults are that range.
struct JoyAxis {
  int index = 0;  ///< position in `Joy::axes`
  double min = -1.0;
  double max = 1.0;
  double center = 0.0;
  bool invert = false;
  /// The signal for raw value `value` (NaN reads as the centre).
  [[nodiscard]] double normalize(double value) const;
};

/// How a `/joy` stream's axes and buttons become raw signals (docs/operator.md). Parsed from a
/// text file in the style of the evdev mapping (format in docs/ros.md):
///
///     # comment
///     device joystick                # or: device sip-n-puff
///     axis x      1                  # axes[1]
///     axis y      0 invert
///     axis twist  3 -1 1 center 0
///     button mode 0                  # buttons[0]
///     timeout 0.5                    # optional: older messages read as neutral
///
/// A joystick needs axes x, y, twist and button mode; a Sip-N-Puff needs axis pressure.
struct JoyMapping {
  InputDeviceKind kind = InputDeviceKind::kJoystick;
  std::optional<JoyAxis> x, y, twist, pressure;
  std::optional<int> mode_button;  ///< position in `Joy::buttons`
  /// `timeout S`: a message older than this reads as neutral (0: never), s. joy_node repeats
  /// its state at `autorepeat_rate`; with a timeout above that period, a joy node that died
  /// without unregistering (which ROS 1 cannot tell from a still stick) stops the motion.
  double timeout_s = 0.0;

  /// Parses mapping text; `source` names it in errors. Throws `telos::InputError` with
  /// `source:line:column` and what was expected.
  [[nodiscard]] static JoyMapping parse(std::string_view text, const std::string& source);
  /// Reads and parses a mapping file. Throws `telos::InputError` if unreadable or invalid.
  [[nodiscard]] static JoyMapping load(const std::string& path);

  /// The largest axis / button index the mapping reads, −1 if none.
  [[nodiscard]] int max_axis_index() const;
  [[nodiscard]] int max_button_index() const;
  /// The sample for one Joy message (`presses` is left 0: the caller counts edges). Returns
  /// nothing when the message has too few axes or buttons for this mapping.
  [[nodiscard]] std::optional<InputSample> map(std::span<const float> axes,
                                               std::span<const std::int32_t> buttons) const;
};

}  // namespace telos::hardware::ros
