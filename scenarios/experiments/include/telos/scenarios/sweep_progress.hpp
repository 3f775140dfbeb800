#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

#include "telos/scenarios/yaml_node.hpp"

namespace telos::scenarios {

/// How a sweep reports progress.
enum class ProgressStyle {
  kAutomatic,  ///< a bar when the stream is a terminal (isatty), else lines
  kBar,        ///< one redrawn line: bar, trials done / total, rate, ETA
  kLines,      ///< one line per finished cell
  kNone,       ///< silent
};

/// Progress of a running sweep, written to a stream (normally stderr). Wall-clock time is used
/// here only for the displayed rate and ETA, never for results.
class SweepProgress {
 public:
  /// Reports on `out` (nothing when null) for a sweep of `total` trials of which `already_done`
  /// were stored before this run.
  SweepProgress(std::FILE* out, ProgressStyle style, std::size_t total, std::size_t already_done);

  /// Notes that `count` more trials are stored; redraws the bar at most ten times a second.
  void trials_stored(std::size_t count);
  /// Notes that every trial of cell `cell` (of `cell_count`) is stored; in line style prints
  /// one line naming the cell's values.
  void cell_finished(std::size_t cell, std::size_t cell_count, const std::vector<Override>& values);
  /// Draws the final state and ends the bar's line.
  void finish();

  /// The style in effect (kAutomatic resolved).
  [[nodiscard]] ProgressStyle style() const { return style_; }

 private:
  [[nodiscard]] double elapsed_s() const;
  void draw();

  std::FILE* out_;
  ProgressStyle style_;
  std::size_t total_;
  std::size_t already_done_;
  std::size_t done_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  bool drawn_ = false;
};

/// The style a `--progress` value names: "auto", "bar", "lines" or "none". Throws
/// `telos::InputError` (key `--progress`) for anything else.
[[nodiscard]] ProgressStyle parse_progress_style(const std::string& name);

/// "12s", "3m05s", "2h01m" (seconds rounded up; "--" when not finite or negative).
[[nodiscard]] std::string format_duration(double seconds);
/// The bar line: "[#####.....]  540/12100 trials (4.5%)  35.2 trials/s  ETA 5m29s". `rate` in
/// trials per second of this run (0 before the first trial: ETA "--"). @pre width >= 1.
[[nodiscard]] std::string format_progress_bar(std::size_t done, std::size_t total, double rate,
                                              std::size_t width = 30);

}  // namespace telos::scenarios
