#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "telos/hardware/input_device.hpp"

namespace telos::hardware {

/// One row of a recorded device log.
struct RecordedSample {
  double t_s = 0.0;  ///< time from the recording's start, s
  InputSample sample;
};

/// A recorded device log played back as an input device, one `poll` per tick of `dt_s`: poll
/// k (from 0) returns the newest row with `t_s <= k dt` (1e-9 s tolerance), the mode presses of
/// every row passed since the previous poll, and neutral before the first row. After the last
/// row's time plus one tick the log has played out: fault `kEndOfFile`, neutral from then on.
///
/// The log is CSV with the header `t_s,x,y,twist,mode_button,pressure` (docs/hardware.md): times
/// strictly increasing from 0, axes and pressure in [−1, 1], `mode_button` 0 or 1.
class RecordedInput final : public InputDevice {
 public:
  /// @pre rows sorted by strictly increasing `t_s >= 0`, values in range (as `load` checks), and
  /// `dt_s > 0`. `name` appears in messages.
  RecordedInput(std::vector<RecordedSample> rows, double dt_s, std::string name);
  /// Reads a log. Throws `telos::InputError` naming `path:line` and the column for a missing
  /// file, a wrong header, a malformed or out-of-range value or a time that does not increase.
  [[nodiscard]] static RecordedInput load(const std::filesystem::path& path, double dt_s);

  const InputSample& poll() override;
  [[nodiscard]] InputFault fault() const override { return fault_; }
  [[nodiscard]] std::string fault_message() const override { return fault_message_; }

 private:
  std::vector<RecordedSample> rows_;
  double dt_s_;
  std::string name_;
  std::int64_t tick_ = 0;
  std::size_t next_ = 0;  // first row not yet passed
  bool held_ = false;     // the button as of the last row passed
  InputSample current_;
  InputFault fault_ = InputFault::kNone;
  std::string fault_message_;
};

}  // namespace telos::hardware
