#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "telos/models/operator/device_signal.hpp"

namespace telos::models {

/// One row of a recorded device log.
struct DeviceLogRow {
  double t_s = 0.0;     ///< time from the recording's start, s
  DeviceSignal signal;  ///< the raw signal from `t_s` on (`button`: the mode button held)
  std::string goal;     ///< the true goal's name, empty without a `goal` column
  int line = 0;         ///< the row's line in the file (1-based), for messages
  int goal_column = 0;  ///< the column (1-based) where the goal label starts, 0 without one
};

/// What tick k of a replay reads from a device log (`DeviceLog::at_tick`).
struct DeviceLogTick {
  static constexpr std::size_t kNoRow = std::numeric_limits<std::size_t>::max();

  /// The newest row's signal as recorded; neutral before the first row and once `ended`.
  DeviceSignal signal;
  /// Mode-button presses (a row whose button is down after one whose button was up, or the
  /// first row with the button down) among the rows passed since tick k − 1.
  int presses = 0;
  std::size_t row = kNoRow;  ///< the newest row with t_s ≤ k·dt, `kNoRow` before the first
  bool ended = false;        ///< the log has played out (see `DeviceLog::at_tick`)
};

/// A recorded raw device session (docs/hardware.md, "Recorded device logs"): the one format
/// replayed by the `device-log` operator of a scenario and by `telos hil --input log:FILE`.
///
/// CSV with the header `t_s,x,y,twist,mode_button,pressure` and optionally a last column `goal`
/// (the true goal's name at that row); times in seconds, strictly increasing from 0 (the first
/// need not be 0); `x, y, twist` (joystick axes) and `pressure` (Sip-N-Puff, puff > 0) finite in
/// [−1, 1]; `mode_button` 0 or 1 (held).
struct DeviceLog {
  std::vector<DeviceLogRow> rows;  ///< at least one
  bool labelled = false;           ///< the log has a `goal` column
  std::string source;              ///< the file name, for messages

  /// What tick `tick` (time k·dt) reads: the newest row with `t_s ≤ k·dt` (1e-9 s tolerance)
  /// and the presses of every row passed since tick k − 1, so a press shorter than a tick still
  /// counts. A pure function of the tick: replaying tick k again gives the same answer. Once
  /// `k·dt` is more than one tick past the last row (beyond `t_last + dt + 1e-9`) the log has
  /// played out: `ended`, neutral. Allocates nothing. @pre `dt_s > 0`.
  [[nodiscard]] DeviceLogTick at_tick(std::int64_t tick, double dt_s) const;
};

/// Reads a device log from `in`; `source` names it in messages. Throws `telos::InputError` with
/// `source:line:column` for an empty input or a wrong header, a row with the wrong number of
/// cells, a cell that is not a finite number (or 0/1 for `mode_button`), a value out of
/// [−1, 1], an empty goal label, a time below 0 or not after the previous row's, and (at the
/// file) a log without rows.
[[nodiscard]] DeviceLog read_device_log(std::istream& in, std::string_view source);
/// Reads the device log at `path` (as above); a file that cannot be opened is an
/// `telos::InputError` naming it.
[[nodiscard]] DeviceLog read_device_log(const std::filesystem::path& path);

/// Writes the header of a device log, with the `goal` column when `labelled`.
void write_device_log_header(std::ostream& out, bool labelled);
/// Writes one row: `t_s`, the signal (shortest round-trip numbers, so a log read back gives
/// the same doubles) and, when `goal` is not empty, the goal label.
/// @pre `goal` contains no ',', '"' or line break.
void write_device_log_row(std::ostream& out, double t_s, const DeviceSignal& signal,
                          std::string_view goal);

/// Writes the rows of one tick of a recorded session (time `t_s`, the tick's `signal` and true
/// `goal`), such that replaying the log (`DeviceLog::at_tick`) gives back the tick's signal and
/// its mode-button presses: `max(signal.presses, 1 if the button went down since the previous
/// tick)`, as the joystick interface counts them. A tick with at most that one press is one row
/// (`write_device_log_row` at `t_s`); a tick with more presses, or a press while the button was
/// already down, is preceded by rows of button releases and presses within 1e-9 s after `t_s`
/// (the replay's time tolerance), the tick's own row last. `previous_button` is the button of the
/// last row written (false before the first); returns the button of the last row now written.
/// @pre as `write_device_log_row`; `signal.presses >= 0`.
bool write_device_log_tick(std::ostream& out, double t_s, const DeviceSignal& signal,
                           bool previous_button, std::string_view goal);

}  // namespace telos::models
