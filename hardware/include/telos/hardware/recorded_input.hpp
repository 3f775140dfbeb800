#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "telos/hardware/input_device.hpp"
#include "telos/models/operator/device_log.hpp"

namespace telos::hardware {

/// A recorded device log (`models::DeviceLog`, docs/hardware.md) played back as an input device,
/// one `poll` per tick of `dt_s`: poll k (from 0) returns what `DeviceLog::at_tick(k, dt_s)`
/// selects — the newest row with `t_s <= k dt` (1e-9 s tolerance), the mode presses of every row
/// passed since the previous poll, neutral before the first row. Once the log has played out
/// (after the last row's time plus one tick): fault `kEndOfFile`, neutral from then on. A `goal`
/// column is read and ignored (a person's intent is the scenario's in hardware in the loop).
class RecordedInput final : public InputDevice {
 public:
  /// @pre `dt_s > 0` (checked). `log.source` names the device in messages.
  RecordedInput(models::DeviceLog log, double dt_s);
  /// Reads the log at `path` (`models::read_device_log`). Throws `telos::InputError` naming
  /// `path:line:column` for a missing file, a wrong header, a malformed or out-of-range value or
  /// a time that does not increase.
  [[nodiscard]] static RecordedInput load(const std::filesystem::path& path, double dt_s);

  const InputSample& poll() override;
  [[nodiscard]] InputFault fault() const override { return fault_; }
  [[nodiscard]] std::string fault_message() const override { return fault_message_; }

 private:
  models::DeviceLog log_;
  double dt_s_;
  std::int64_t tick_ = 0;  // the next poll's tick
  InputSample current_;
  InputFault fault_ = InputFault::kNone;
  std::string fault_message_;
};

}  // namespace telos::hardware
