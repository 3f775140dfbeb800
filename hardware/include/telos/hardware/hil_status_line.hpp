#pragma once
/// @file The live status of a hardware-in-the-loop run, printed while it runs: simulated time,
/// control mode, the driving estimator's MAP goal and confidence, α and the link's health. On a
/// terminal one line is rewritten in place ten times per second; otherwise (a log file, a pipe)
/// one full line is written per second of the trial.

#include <array>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>

namespace telos::hardware {

/// How the status is shown.
enum class StatusStyle : std::uint8_t {
  kLive,   ///< one line rewritten in place (carriage return), every 0.1 s of the trial
  kLines,  ///< one line per second of the trial
  kNone,   ///< nothing
};

/// The style `auto` means: live when `stream` is a terminal, lines otherwise.
[[nodiscard]] StatusStyle automatic_status_style(std::FILE* stream);

/// One tick's status.
struct HilStatus {
  double t_s = 0.0;               ///< simulated time, tick × dt (s)
  std::string_view mode;          ///< the active control mode's name
  std::string_view estimator;     ///< the estimator shown ("rbii-2", or the one that assists)
  std::string_view map_goal;      ///< its most probable goal
  double confidence = 0.0;        ///< its confidence C
  double alpha = 0.0;             ///< the blending weight alpha
  bool fresh = false;             ///< a state arrived from the driver during this tick
  std::uint64_t states_lost = 0;  ///< states the driver sent that never arrived, so far
  std::int64_t ticks_without_state = 0;  ///< ticks without a fresh state, so far
};

/// Prints `HilStatus` at the style's rate. Writes to a fixed buffer: allocates nothing.
class HilStatusLine {
 public:
  /// `stream` must outlive the line. @pre `dt_s > 0`.
  HilStatusLine(StatusStyle style, std::FILE* stream, double dt_s);

  /// Shows `status` when tick `tick` is due (tick 0, then every 0.1 s or 1 s of the trial).
  void update(std::int64_t tick, const HilStatus& status);
  /// Ends a live line with a newline, so that what follows starts on its own line.
  void finish();

  /// The text of one status, without a line end, e.g.
  /// `t 12.30 s  mode translation  rbii-2 cup_left C 0.82  alpha 0.55  link ok (lost 0, 3
  /// ticks without state)`. Returns the length written (at most `out.size() - 1`).
  static std::size_t format(const HilStatus& status, std::span<char> out);

 private:
  StatusStyle style_;
  std::FILE* stream_;
  std::int64_t every_ticks_;
  bool open_line_ = false;
  std::array<char, 256> buffer_{};
};

}  // namespace telos::hardware
