#pragma once
/// @file Real-time pacing, separate from stepping (docs/design.md): the wall clock picks *when* the
/// next tick runs; `dt` never changes. Tick k is due at `start + (k + slip) * dt`, where `start`
/// is when the first tick began and `slip` is the number of whole ticks the loop has lost so far.
///
///     slot = pacer.next()   // sleeps until tick k is due (absolute deadline), then:
///       lateness = now - due(k)
///       overrun  = lateness > overrun_threshold
///       behind   = floor(lateness / dt)      // whole ticks lost in this wait
///       slip    += behind                    // the schedule moves: no burst of catch-up ticks
///       stop     = slip > max_ticks_behind   // fell too far behind: the caller stops safely
///
/// A late loop therefore never runs ticks back to back to catch up; it loses wall time instead,
/// and when it has lost more than `max_ticks_behind` ticks in total the run must end.

#include <cstdint>

#include "telos/hardware/lateness_histogram.hpp"
#include "telos/hardware/wall_clock.hpp"

namespace telos::hardware {

struct PacerOptions {
  double dt_s = 0.01;  ///< tick length, s (docs/design.md, "The kernel")
  /// A tick starting later than this after its deadline is an overrun, s.
  double overrun_threshold_s = 0.001;
  /// Stop once the loop has lost more than this many whole ticks in total.
  std::int64_t max_ticks_behind = 10;
};

/// One tick's start, as the pacer saw it.
struct TickSlot {
  std::int64_t tick = 0;    ///< 0, 1, 2, …: consecutive, never skipped
  double lateness_s = 0.0;  ///< start time minus deadline, s (>= 0)
  bool overrun = false;     ///< lateness above the threshold
  std::int64_t slip = 0;    ///< whole ticks lost so far
  bool stop = false;        ///< more than `max_ticks_behind` lost: end the run safely now
};

/// What the pacer measured over a run.
struct TimingReport {
  double dt_s = 0.0;
  std::int64_t ticks = 0;     ///< ticks started
  std::int64_t overruns = 0;  ///< ticks later than the threshold
  double overrun_threshold_s = 0.0;
  std::int64_t slip = 0;  ///< whole ticks lost
  std::int64_t max_ticks_behind = 0;
  bool fell_behind = false;  ///< the stop condition fired
  LatenessStats lateness;    ///< over every tick but the first (which defines the schedule)
};

/// Paces a loop at a fixed `dt` against a wall clock. Not thread-safe; one per loop.
class Pacer {
 public:
  /// @pre `options.dt_s > 0` and finite, `overrun_threshold_s >= 0`, `max_ticks_behind >= 0`;
  /// throws `telos::InputError` otherwise. `clock` must outlive the pacer.
  explicit Pacer(PacerOptions options = {}, WallClock& clock = monotonic_clock());

  /// Waits until the next tick is due and returns it. The first call starts the schedule and
  /// returns at once. After a slot with `stop`, further calls keep returning `stop`.
  TickSlot next();
  /// The time of the next deadline on the clock's time line, ns (for waiting on other events).
  [[nodiscard]] std::int64_t next_deadline_ns() const;
  [[nodiscard]] TimingReport report() const;
  [[nodiscard]] const PacerOptions& options() const { return options_; }

 private:
  PacerOptions options_;
  WallClock* clock_;
  std::int64_t dt_ns_;
  std::int64_t threshold_ns_;
  std::int64_t start_ns_ = 0;
  std::int64_t next_tick_ = 0;
  std::int64_t slip_ = 0;
  std::int64_t overruns_ = 0;
  bool stopped_ = false;
  LatenessHistogram histogram_;
};

}  // namespace telos::hardware
