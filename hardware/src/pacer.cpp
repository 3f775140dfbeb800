#include "telos/hardware/pacer.hpp"

#include <cmath>
#include <string>

#include "telos/core/input_error.hpp"

namespace telos::hardware {
namespace {

PacerOptions validated(PacerOptions o) {
  if (!(std::isfinite(o.dt_s) && o.dt_s > 0.0 && o.dt_s < 1e3)) {
    throw InputError(InputLocation("pacer"),
                     "dt_s must be finite and in (0, 1000) s, got " + std::to_string(o.dt_s));
  }
  if (!(std::isfinite(o.overrun_threshold_s) && o.overrun_threshold_s >= 0.0)) {
    throw InputError(InputLocation("pacer"), "overrun_threshold_s must be finite and >= 0");
  }
  if (o.max_ticks_behind < 0) {
    throw InputError(InputLocation("pacer"), "max_ticks_behind must be >= 0");
  }
  return o;
}

}  // namespace

Pacer::Pacer(PacerOptions options, WallClock& clock)
    : options_(validated(options)),
      clock_(&clock),
      dt_ns_(std::llround(options_.dt_s * 1e9)),
      threshold_ns_(std::llround(options_.overrun_threshold_s * 1e9)) {}

std::int64_t Pacer::next_deadline_ns() const { return start_ns_ + (next_tick_ + slip_) * dt_ns_; }

TickSlot Pacer::next() {
  TickSlot slot;
  slot.tick = next_tick_;
  if (next_tick_ == 0) {
    start_ns_ = clock_->now_ns();
  } else if (!stopped_) {
    const std::int64_t due = next_deadline_ns();
    clock_->sleep_until_ns(due);
    const std::int64_t late_ns = std::max<std::int64_t>(clock_->now_ns() - due, 0);
    histogram_.add(late_ns);
    slot.lateness_s = static_cast<double>(late_ns) * 1e-9;
    slot.overrun = late_ns > threshold_ns_;
    if (slot.overrun) ++overruns_;
    // Whole ticks lost are given up, not made up: the schedule moves on by that many.
    slip_ += late_ns / dt_ns_;
    if (slip_ > options_.max_ticks_behind) stopped_ = true;
  }
  slot.slip = slip_;
  slot.stop = stopped_;
  ++next_tick_;
  return slot;
}

TimingReport Pacer::report() const {
  TimingReport r;
  r.dt_s = options_.dt_s;
  r.ticks = next_tick_;
  r.overruns = overruns_;
  r.overrun_threshold_s = options_.overrun_threshold_s;
  r.slip = slip_;
  r.max_ticks_behind = options_.max_ticks_behind;
  r.fell_behind = stopped_;
  r.lateness = histogram_.stats();
  return r;
}

}  // namespace telos::hardware
