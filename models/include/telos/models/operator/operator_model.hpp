#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace telos::models {

/// How an operator produces its commands (`operator.model`, docs/operator.md).
enum class OperatorModel : std::uint8_t {
  kBoltzmann,    ///< each tick's direction drawn independently from RBII-2's likelihood
  kSubmovement,  ///< minimum-jerk submovements toward noisy aimed points, with reaction gaps
  kCorrelated,   ///< a persistent (Ornstein–Uhlenbeck) direction error plus a constant bias
  kLog,          ///< a recorded Cartesian command log replayed as joystick commands
  kDeviceLog,    ///< a recorded raw device log replayed through the scenario's interface
};

/// "boltzmann", "submovement", "correlated", "log", "device-log".
[[nodiscard]] std::string_view operator_model_name(OperatorModel model);
/// The model called `name`, or nothing.
[[nodiscard]] std::optional<OperatorModel> parse_operator_model(std::string_view name);

}  // namespace telos::models
