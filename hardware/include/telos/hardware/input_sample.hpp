#pragma once

#include <cstdint>
#include <string_view>

namespace telos::hardware {

/// Raw device signals (docs/operator.md) at one instant. Neutral (zero, released) means no motion.
struct InputSample {
  double x = 0.0;            ///< joystick forward/back axis, [−1, 1]
  double y = 0.0;            ///< joystick left/right axis, [−1, 1]
  double twist = 0.0;        ///< joystick twist, [−1, 1]
  bool mode_button = false;  ///< held now
  int mode_presses = 0;      ///< presses (release → press) since the previous `poll`
  double pressure = 0.0;     ///< Sip-N-Puff, [−1, 1], puff > 0
  bool connected = true;     ///< false once the device failed: the sample is neutral
};

/// Why a device stopped delivering.
enum class InputFault : std::uint8_t {
  kNone,
  kEndOfFile,   ///< the stream ended (writer closed, recorded log played out)
  kDeviceGone,  ///< ENODEV: the device was unplugged (or its publisher left)
  kReadError,   ///< any other read error
};

/// "none", "end-of-file", "device-gone", "read-error".
[[nodiscard]] std::string_view input_fault_name(InputFault fault);

}  // namespace telos::hardware
