#include "telos/hardware/arm_driver.hpp"

#include <algorithm>

#include "telos/core/check.hpp"

namespace telos::hardware {

PlantStep KinematicPlant::step(const JointArray& q, double gripper, const JointArray& qd,
                               double gripper_rate, double dt_s) const {
  PlantStep out;
  out.qd = qd;
  for (std::size_t j = 0; j < 6; ++j) {
    const double next = q[j] + qd[j] * dt_s;
    const double lo = limits_.lower(static_cast<int>(j));
    const double hi = limits_.upper(static_cast<int>(j));
    if (next < lo || next > hi) {
      out.q[j] = std::clamp(next, lo, hi);
      out.qd[j] = 0.0;
      out.at_joint_limit = true;
    } else {
      out.q[j] = next;
    }
  }
  out.gripper = std::clamp(gripper + gripper_rate * dt_s, 0.0, 1.0);
  return out;
}

ArmDriver::ArmDriver(ArmDriverOptions options)
    : options_(std::move(options)),
      default_plant_(options_.limits),
      plant_(options_.plant != nullptr ? options_.plant : &default_plant_),
      q_(options_.initial_joints),
      gripper_(options_.initial_gripper) {
  TELOS_CHECK(options_.dt_s > 0.0, "driver dt must be positive");
  TELOS_CHECK(options_.watchdog_ticks >= 1, "watchdog must be at least one tick");
}

Receipt ArmDriver::receive(std::span<const std::uint8_t> datagram) {
  const Receipt r = receiver_.offer(datagram);
  counters_.commands = receiver_.counters();
  return r;
}

void ArmDriver::step() {
  const std::uint64_t accepted = receiver_.counters().accepted - accepted_before_step_;
  accepted_before_step_ = receiver_.counters().accepted;
  if (accepted > 0) {
    counters_.superseded += accepted - 1;
    active_ = receiver_.newest();
    ++counters_.applied;
    if ((active_->flags & command_flags::kStop) != 0) ++counters_.stop_commands;
    ticks_since_fresh_ = 0;
  } else {
    ++ticks_since_fresh_;
  }
  const bool was_watchdog = watchdog_active();
  status_ = 0;
  qd_ = {};
  gripper_rate_ = 0.0;
  if (active_ && ticks_since_fresh_ >= options_.watchdog_ticks) {
    status_ |= driver_status::kWatchdog;
    ++counters_.ticks_watchdog;
    const bool was_moving = std::any_of(active_->velocity.begin(), active_->velocity.end(),
                                        [](double v) { return v != 0.0; });
    if (!was_watchdog && was_moving && (active_->flags & command_flags::kStop) == 0) {
      ++counters_.watchdog_trips;
    }
  } else if (active_ && (active_->flags & command_flags::kStop) != 0) {
    status_ |= driver_status::kStopped;
  } else if (active_) {
    JointArray v = active_->velocity;
    bool ok = true;
    if (active_->mode == CommandMode::kCartesian) {
      const SafeCommand twist = make_safe(CommandMode::kCartesian, v, 0.0, options_.limits);
      if ((twist.flags & command_flags::kClamped) != 0) status_ |= driver_status::kClamped;
      if (const auto resolved = plant_->resolve_twist(q_, twist.velocity, options_.dt_s)) {
        v = *resolved;
      } else {
        ok = false;
        status_ |= driver_status::kUnsupported;
        ++counters_.unsupported;
      }
    }
    if (ok) {
      const SafeCommand safe =
          make_safe(CommandMode::kJoint, v, active_->gripper_rate, options_.limits);
      if ((safe.flags & command_flags::kClamped) != 0) status_ |= driver_status::kClamped;
      if ((status_ & driver_status::kClamped) != 0 && ticks_since_fresh_ == 0) {
        ++counters_.clamped;
      }
      qd_ = safe.velocity;
      gripper_rate_ = safe.gripper_rate;
    }
  }
  const bool moving = std::any_of(qd_.begin(), qd_.end(), [](double v) { return v != 0.0; });
  if (moving) ++counters_.ticks_moving;
  stale_motion_run_ = (moving && ticks_since_fresh_ > 0) ? stale_motion_run_ + 1 : 0;
  counters_.max_stale_motion_ticks = std::max(counters_.max_stale_motion_ticks, stale_motion_run_);

  const PlantStep moved = plant_->step(q_, gripper_, qd_, gripper_rate_, options_.dt_s);
  q_ = moved.q;
  qd_ = moved.qd;
  gripper_ = moved.gripper;
  if (moved.at_joint_limit) status_ |= driver_status::kJointLimit;
  ++counters_.ticks;
}

StatePacket ArmDriver::make_state() {
  StatePacket s;
  s.status = status_;
  s.sequence = next_sequence_++;
  if (active_) {
    s.command_sequence = active_->sequence;
    s.tick_echo = active_->tick;
  }
  s.joint_angle = q_;
  s.joint_velocity = qd_;
  s.gripper = gripper_;
  return s;
}

}  // namespace telos::hardware
