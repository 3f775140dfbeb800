#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

#include "telos/models/operator/operator.hpp"

namespace telos::models {

/// Recorded raw device signals, one row per tick from tick 0, with optional true-goal labels.
struct DeviceLog {
  std::vector<DeviceSignal> rows;
  std::vector<std::size_t> goals;  ///< empty, or one label per row
  std::string source;              ///< file name, for error messages
};

/// Reads a device log as CSV with the header `tick,axis_x,axis_y,axis_twist,button,pressure`
/// and optionally a last column `goal` (an index). Ticks must be 0, 1, 2, …; button is 0 or 1;
/// values must parse completely (range checks are the interface's, at replay). Throws
/// `telos::InputError` with `source:line:column` on any malformed cell.
[[nodiscard]] DeviceLog read_device_log(std::istream& in, std::string_view source);

/// An operator that replays a recorded device log: the same path a real input device takes. It
/// ignores the plant and the provider, draws nothing, and after the last row returns a neutral
/// signal with status `kLogEnded`.
class LogOperator final : public Operator {
 public:
  /// Throws `telos::InputError` when `log.goals` is neither empty nor one label per row.
  explicit LogOperator(DeviceLog log);

  [[nodiscard]] OperatorState initial_state(RandomStream& rng) const override;
  [[nodiscard]] OperatorOutput step(const OperatorInput& input, const ControlInterface& interface,
                                    const InterfaceState& display,
                                    const ReferenceProvider& references, OperatorState* state,
                                    RandomStream& rng) const override;
  [[nodiscard]] std::size_t size() const { return log_.rows.size(); }

 private:
  DeviceLog log_;
};

}  // namespace telos::models
