#include "telos/hardware/bridge.hpp"

#include <algorithm>
#include <cmath>

#include "telos/core/check.hpp"

namespace telos::hardware {

std::string_view hil_stop_name(HilStop stop) {
  switch (stop) {
    case HilStop::kRunning:
      return "running";
    case HilStop::kCompleted:
      return "completed";
    case HilStop::kControllerFailed:
      return "controller-failed";
    case HilStop::kNoDriver:
      return "no-driver";
    case HilStop::kMissingState:
      return "missing-state";
    case HilStop::kDriverUnreachable:
      return "driver-unreachable";
    case HilStop::kStaleState:
      return "stale-state";
    case HilStop::kFellBehind:
      return "fell-behind";
    case HilStop::kBadState:
      return "bad-state";
    case HilStop::kInterrupted:
      return "interrupted";
  }
  return "unknown";
}

std::string_view hil_fault_name(HilFault fault) {
  switch (fault) {
    case HilFault::kStateLoss:
      return "state-loss";
    case HilFault::kDuplicateState:
      return "duplicate-state";
    case HilFault::kOutOfOrderState:
      return "out-of-order-state";
    case HilFault::kCorruptState:
      return "corrupt-state";
    case HilFault::kStateLatency:
      return "state-latency";
    case HilFault::kMissingState:
      return "missing-state";
    case HilFault::kDriverWatchdog:
      return "driver-watchdog";
    case HilFault::kDriverUnreachable:
      return "driver-unreachable";
    case HilFault::kCommandClamped:
      return "command-clamped";
    case HilFault::kNonFiniteCommand:
      return "non-finite-command";
    case HilFault::kOverrun:
      return "overrun";
    case HilFault::kFellBehind:
      return "fell-behind";
    case HilFault::kInputDevice:
      return "input-device";
    case HilFault::kBadState:
      return "bad-state";
    case HilFault::kCollision:
      return "collision";
  }
  return "unknown";
}

Bridge::Bridge(RobotLink& link, BridgeOptions options) : link_(&link), options_(options) {
  TELOS_CHECK(options_.missing_state_ticks >= 1, "missing_state_ticks must be >= 1");
  TELOS_CHECK(options_.first_state_timeout_ticks >= 1, "first_state_timeout_ticks must be >= 1");
  TELOS_CHECK(options_.stop_repeats >= 1, "stop_repeats must be >= 1");
}

Bridge::~Bridge() {
  // An exception unwound past the loop after the arm was commanded: stop it all the same.
  if (!finished_ && report_.commands > 0) finish(last_tick_, HilStop::kControllerFailed);
}

void Bridge::reject_state(const StateVerdict& verdict) {
  if (!bad_state_.ok()) return;
  bad_state_ = verdict;
  note_fault(HilFault::kBadState);
  stop_ = HilStop::kBadState;
}

std::optional<StatePacket> Bridge::begin_tick(std::int64_t tick) {
  std::optional<StatePacket> fresh = link_->poll();
  if (finished_) return fresh;
  const ReceiveCounters& c = link_->counters().states;
  if (c.lost > 0) note_fault(HilFault::kStateLoss);
  if (c.duplicates > 0) note_fault(HilFault::kDuplicateState);
  if (c.out_of_order > 0) note_fault(HilFault::kOutOfOrderState);
  if (c.malformed_total > 0) note_fault(HilFault::kCorruptState);
  if (link_->peer_unreachable()) note_fault(HilFault::kDriverUnreachable);
  // Past the checksum, a NaN or an undefined status bit is the driver's doing, not transit's.
  if (c.malformed[static_cast<std::size_t>(PacketError::kNonFinite)] > 0) {
    reject_state({StateProblem::kNonFinite, -1, 0.0});
  } else if (c.malformed[static_cast<std::size_t>(PacketError::kUnknownFlags)] > 0) {
    reject_state({StateProblem::kUnknownStatus, -1, 0.0});
  }
  if (fresh) {
    const StateVerdict verdict = check_state(*fresh, options_.state_ranges);
    // An impossible state never becomes the controller's view of the arm.
    if (!verdict.ok()) reject_state(verdict);
    if (!bad_state_.ok()) return std::nullopt;
  }
  if (fresh) {
    latest_ = fresh;
    ticks_since_state_ = 0;
    if ((fresh->status & driver_status::kWatchdog) != 0) {
      ++report_.watchdog_states;
      note_fault(HilFault::kDriverWatchdog);
    }
    if (tick >= 0 && fresh->tick_echo >= 0) {
      const std::int64_t age = tick - fresh->tick_echo;
      report_.max_state_age_ticks = std::max(report_.max_state_age_ticks, age);
      if (age > options_.latency_warning_ticks) note_fault(HilFault::kStateLatency);
      if (options_.stale_state_ticks > 0 && age > options_.stale_state_ticks) {
        stop_ = HilStop::kStaleState;
      }
    }
    return fresh;
  }
  ++ticks_since_state_;
  if (latest_) {
    ++report_.ticks_without_state;
    report_.max_ticks_without_state = std::max(report_.max_ticks_without_state, ticks_since_state_);
    // One tick without a state is phase jitter between two free-running 100 Hz loops.
    if (ticks_since_state_ >= 2) note_fault(HilFault::kMissingState);
    if (ticks_since_state_ > options_.missing_state_ticks) {
      stop_ = link_->peer_unreachable() ? HilStop::kDriverUnreachable : HilStop::kMissingState;
    }
  } else if (ticks_since_state_ > options_.first_state_timeout_ticks) {
    stop_ = link_->peer_unreachable() ? HilStop::kDriverUnreachable : HilStop::kNoDriver;
  }
  return fresh;
}

void Bridge::transmit(std::int64_t tick, const SafeCommand& safe, std::uint16_t extra_flags) {
  CommandPacket p;
  p.flags = static_cast<std::uint16_t>(safe.flags | extra_flags);
  p.sequence = next_sequence_++;
  p.mode = options_.mode;
  p.tick = tick;
  p.velocity = safe.velocity;
  p.gripper_rate = safe.gripper_rate;
  // make_safe guarantees this; a NaN on the wire would be a bug here, not bad input.
  TELOS_CHECK(std::all_of(p.velocity.begin(), p.velocity.end(),
                          [](double v) { return std::isfinite(v); }) &&
                  std::isfinite(p.gripper_rate),
              "a non-finite command reached the link");
  last_command_ = p;
  ++report_.commands;
  (void)link_->send(p);
}

void Bridge::send(std::int64_t tick, const std::array<double, 6>& velocity, double gripper_rate) {
  if (finished_ || stop_ != HilStop::kRunning) return;
  last_tick_ = tick;
  const SafeCommand safe = make_safe(options_.mode, velocity, gripper_rate, options_.limits);
  if ((safe.flags & command_flags::kClamped) != 0) {
    ++report_.clamped;
    note_fault(HilFault::kCommandClamped);
  }
  if ((safe.flags & command_flags::kNonFinite) != 0) {
    ++report_.non_finite;
    note_fault(HilFault::kNonFiniteCommand);
  }
  transmit(tick, safe, 0);
}

void Bridge::finish(std::int64_t tick, HilStop reason) {
  if (finished_) return;
  if (stop_ == HilStop::kRunning) stop_ = reason;
  const SafeCommand zero;
  for (int i = 0; i < options_.stop_repeats; ++i) {
    transmit(tick, zero, command_flags::kStop);
    ++report_.stop_commands;
  }
  finished_ = true;
}

}  // namespace telos::hardware
