#include "telos/models/operator/simulated_operator.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "raw_signal_check.hpp"
#include "telos/core/boltzmann_direction.hpp"
#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"
#include "telos/core/same_bits.hpp"
#include "telos/models/assist/potential_field.hpp"

namespace telos::models {

namespace {

/// A stick pushed to its round rim along the unit `direction`, read by axes that saturate at ±1:
/// clamp(g · direction) with g uniform in [1, max_gain] per push (1: at full speed; √2: a full
/// square on diagonals).
SmallVec rim_command(const SmallVec& direction, double max_gain, RandomStream& rng) {
  const double gain = max_gain > 1.0 ? rng.uniform(1.0, max_gain) : 1.0;
  return (gain * direction).cwiseMax(-1.0).cwiseMin(1.0);
}

Clock make_clock(double dt_s, const std::string& source) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw InputError(InputLocation(source), "dt_s: expected a finite positive tick length, got " +
                                                detail::format_double(dt_s));
  }
  return Clock(dt_s);
}

double switch_time_s(const OperatorParams& p, InterfaceKind kind) {
  return kind == InterfaceKind::kJoystick ? p.switch_time_joystick_s : p.switch_time_sip_n_puff_s;
}

// The mode whose subspace carries the largest share of the weighted wanted twist, keeping the
// active mode unless another beats it by `hysteresis` or the active one carries nothing.
ControlMode choose_mode(const ControlInterface& interface, ControlMode active,
                        const Twist& weighted, double hysteresis) {
  const double total = weighted.squaredNorm();
  if (total <= 0.0) return active;
  ControlMode best = active;
  double best_share = -1.0;
  double active_share = 0.0;
  for (const ControlMode mode : interface.modes()) {
    if (mode == ControlMode::kFinger) continue;
    const double share = project_to_mode(weighted, mode).squaredNorm() / total;
    if (share > best_share) {
      best_share = share;
      best = mode;
    }
    if (mode == active) active_share = share;
  }
  if (active != ControlMode::kFinger && active_share > 0.0 &&
      active_share + hysteresis >= best_share) {
    return active;
  }
  return best;
}

void zero_small(Vec3* v, double threshold) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs((*v)[i]) < threshold) (*v)[i] = 0.0;
  }
}

}  // namespace

SimulatedOperator::SimulatedOperator(SimulatedOperatorConfig config)
    : config_(std::move(config)),
      clock_(make_clock(config_.dt_s, config_.source)),
      correlated_(config_.params, clock_.dt()),
      submovement_(config_.params, clock_),
      hesitation_(config_.params, clock_) {
  const std::string& source = config_.source;
  if (config_.model == OperatorModel::kLog || config_.model == OperatorModel::kDeviceLog) {
    throw InputError(InputLocation(source),
                     "operator.model: a simulated operator is boltzmann, submovement or "
                     "correlated; a log is replayed by a log operator");
  }
  config_.params.validate(source);
  validate_goals(config_.goals, source);
  const auto delay = clock_.ticks(config_.params.reaction_delay_s);
  if (delay >= static_cast<std::int64_t>(OperatorState::kDelayCapacity)) {
    throw InputError(InputLocation(source),
                     "operator.reaction_delay_s: at most " +
                         std::to_string(OperatorState::kDelayCapacity - 1) + " ticks (" +
                         detail::format_double(clock_.time(OperatorState::kDelayCapacity - 1)) +
                         " s), got " + detail::format_double(config_.params.reaction_delay_s));
  }
  delay_ticks_ = static_cast<std::size_t>(delay);
  // The arm's motion is judged over 0.2 s (or what the ring buffer still holds behind the delay).
  release_window_ticks_ =
      std::min<std::size_t>(static_cast<std::size_t>(std::max<std::int64_t>(1, clock_.ticks(0.2))),
                            OperatorState::kDelayCapacity - 1 - delay_ticks_);
  // Validate the intent spec now, so that a bad script fails at load time, not at trial start.
  if (const auto* script = std::get_if<std::vector<ScriptedIntent>>(&config_.intent)) {
    (void)IntentSchedule::scripted(*script, config_.goals.size(), clock_, source);
  } else {
    std::get<IntentDrawOptions>(config_.intent).validate(config_.goals.size(), source);
  }
  // First-order low pass of white noise with corner f: x ← a x + σ √(1 − a²) n keeps s.d. σ.
  tremor_decay_ =
      std::exp(-2.0 * std::numbers::pi * config_.params.tremor_bandwidth_hz * clock_.dt());
  tremor_drive_ = config_.params.tremor_sd * std::sqrt(1.0 - tremor_decay_ * tremor_decay_);
}

OperatorState SimulatedOperator::initial_state(RandomStream& rng) const {
  OperatorState s;
  // The schedule comes from its own child stream: the same seed gives the same intents whatever
  // the operator's noise parameters or interface.
  RandomStream intent_rng = rng.split("intent");
  if (const auto* script = std::get_if<std::vector<ScriptedIntent>>(&config_.intent)) {
    s.schedule = IntentSchedule::scripted(*script, config_.goals.size(), clock_, config_.source);
  } else {
    s.schedule = IntentSchedule::drawn(std::get<IntentDrawOptions>(config_.intent),
                                       config_.goals.size(), clock_, config_.source, intent_rng);
  }
  // Tremor starts in its stationary distribution.
  if (config_.params.tremor_sd > 0.0) {
    for (double& x : s.tremor) x = config_.params.tremor_sd * rng.normal();
  }
  if (config_.model == OperatorModel::kCorrelated) correlated_.start(&s.model.direction_error, rng);
  return s;
}

OperatorOutput SimulatedOperator::step(const OperatorInput& input,
                                       const ControlInterface& interface,
                                       const InterfaceState& display,
                                       const ReferenceProvider& references, OperatorState* state,
                                       RandomStream& rng) const {
  TELOS_CHECK(state != nullptr, "SimulatedOperator::step needs a state");
  TELOS_CHECK(input.tick == state->last_tick + 1, "operator steps must come once per tick");
  const OperatorParams& p = config_.params;
  state->last_tick = input.tick;
  state->seen.push(input.ee_pose);
  if (p.tremor_sd > 0.0) {
    // The joystick's axes take channels 0-2, a pressure signal channel 3 (below): the channels
    // this interface never reads are left as they are, their draws skipped rather than computed,
    // so that every later draw is the same.
    const bool axes = interface.kind() == InterfaceKind::kJoystick;
    for (std::size_t i = 0; i < state->tremor.size(); ++i) {
      if ((i < 3) == axes) {
        state->tremor[i] = tremor_decay_ * state->tremor[i] + tremor_drive_ * rng.normal();
      } else {
        rng.skip_normal();
      }
    }
  }
  if (config_.model == OperatorModel::kCorrelated) {
    correlated_.advance(&state->model.direction_error, rng);
  }

  OperatorOutput out;
  const std::size_t goal = state->schedule.goal_at(input.tick);
  out.intended_goal = goal;
  if (goal != state->goal) {
    // Replanned from where the arm is now (the planner sees the true configuration).
    const ReplanRequest request{input.tick, input.joints, input.ee_pose, goal,
                                config_.goals[goal].pose};
    ReplanResult result = references.plan(request);
    TELOS_CHECK(result.status != ReplanStatus::kOk || result.reference != nullptr,
                "a reference provider returned ok without a reference");
    out.replanned = true;
    out.replan_status = result.status;
    state->goal = goal;
    state->plan_status = result.status;
    state->reference = result.status == ReplanStatus::kOk ? std::move(result.reference) : nullptr;
    state->look_ahead.reset();
    state->progress_m = 0.0;
    state->pulse_accumulator = 0.0;
    SubmovementGenerator::reset(&state->model);
    Hesitation::reset(&state->model);
    if (state->phase != OperatorPhase::kDone) state->phase = OperatorPhase::kReach;
  }

  const ControlMode active = interface.active_mode(display);
  DeviceSignal signal;
  bool hand_on_device = true;  // tremor reaches the raw signal only while the device is used
  const Pose& goal_pose = config_.goals[goal].pose;
  const Pose& seen = state->seen.delayed(delay_ticks_);
  const Vec3 to_goal = goal_pose.position - seen.position;
  const Vec3 rot = rotation_error(seen.orientation, goal_pose.orientation);

  // Phase changes.
  if (state->phase == OperatorPhase::kReach && to_goal.norm() < p.ready_position_m &&
      rot.norm() < p.ready_rotation_rad) {
    state->phase = OperatorPhase::kGrasp;
  } else if (state->phase == OperatorPhase::kGrasp) {
    if (input.gripper_closure >= 1.0) {
      state->phase = OperatorPhase::kDone;
    } else if (to_goal.norm() > 2.0 * p.ready_position_m ||
               rot.norm() > 2.0 * p.ready_rotation_rad) {
      state->phase = OperatorPhase::kReach;  // pushed away from the goal: go back
    }
  }

  // What the operator wants to do, and in which mode.
  ControlMode wanted_mode = active;
  Twist want = Twist::Zero();
  if (state->presses_left == 0 && state->phase == OperatorPhase::kReach && state->reference) {
    const ReferenceTarget target = look_ahead(seen.position, state);
    state->progress_m = target.progress_m;
    const bool near = to_goal.norm() <= p.align_radius_m;
    Vec3 v = near ? to_goal : Vec3(target.pose.position - seen.position);
    Vec3 w = near ? rot : Vec3::Zero();
    Vec3 v_db = v;
    Vec3 w_db = w;
    zero_small(&v_db, p.deadband_position_m);
    zero_small(&w_db, p.deadband_rotation_rad);
    if (!v_db.isZero(0.0) || !w_db.isZero(0.0)) {
      v = v_db;
      w = w_db;
    }
    want << v, w;
    Twist weighted;
    weighted << v, p.rotation_length_scale_m * w;
    wanted_mode = choose_mode(interface, active, weighted, p.mode_hysteresis);
  } else if (state->presses_left == 0 && state->phase == OperatorPhase::kGrasp) {
    wanted_mode = ControlMode::kFinger;
  }
  if (state->presses_left == 0 && wanted_mode != active) {
    const ModeSwitchPlan plan = interface.switch_plan(active, wanted_mode);
    state->presses_left = plan.presses;
    state->press_direction = plan.direction;
    state->press_tick = 0;
  }

  if (state->presses_left > 0) {
    SubmovementGenerator::interrupt(&state->model);
    // Each switch action: hold the press, then release and wait out the rest of the switch time
    // (the release also unlocks a Sip-N-Puff).
    const std::int64_t total =
        std::max<std::int64_t>(2, clock_.ticks(switch_time_s(p, interface.kind())));
    const std::int64_t hold = std::clamp<std::int64_t>(clock_.ticks(p.press_hold_s), 1, total - 1);
    if (state->press_tick < hold) signal = interface.switch_signal(state->press_direction);
    if (++state->press_tick >= total) {
      --state->presses_left;
      state->press_tick = 0;
    }
    out.status = OperatorStatus::kSwitchingMode;
  } else if (state->phase == OperatorPhase::kDone) {
    hand_on_device = false;
    out.status = OperatorStatus::kDone;
  } else if (!state->reference) {
    out.status = OperatorStatus::kNoReference;
  } else if (display.locked) {
    // An unintended hard reading locked the interface: let go so that it unlocks.
    hand_on_device = false;
    out.status = OperatorStatus::kMoving;
  } else if (state->phase == OperatorPhase::kGrasp) {
    SmallVec close(1);
    close[0] = 1.0;
    signal = interface.move_signal(active, close);
    out.status = OperatorStatus::kGrasping;
  } else {
    out.status = OperatorStatus::kMoving;
    signal = move(interface, active, want, state, rng);
  }

  // Tremor on the raw channels, then the device's physical range.
  if (p.tremor_sd > 0.0 && hand_on_device) {
    if (interface.kind() == InterfaceKind::kJoystick) {
      for (std::size_t i = 0; i < 3; ++i) signal.axes[i] += state->tremor[i];
    } else if (signal.pressure != 0.0) {
      signal.pressure += state->tremor[3];
    }
  }
  for (double& a : signal.axes) a = std::clamp(a, -1.0, 1.0);
  signal.pressure = std::clamp(signal.pressure, -1.0, 1.0);
  out.signal = signal;
  return out;
}

ReferenceTarget SimulatedOperator::look_ahead(const Vec3& seen, OperatorState* state) const {
  std::optional<LookAheadMemo>& memo = state->look_ahead;
  if (!memo || !same_bits(memo->position, seen) ||
      !same_bits(memo->progress_hint_m, state->progress_m)) {
    memo = LookAheadMemo{
        seen, state->progress_m,
        state->reference->look_ahead(seen, state->progress_m, config_.params.look_ahead_m)};
  }
  return memo->target;
}

DeviceSignal SimulatedOperator::move(const ControlInterface& interface, ControlMode active,
                                     const Twist& want, OperatorState* state,
                                     RandomStream& rng) const {
  if (hesitation_.idle(&state->model, rng)) {
    SubmovementGenerator::interrupt(&state->model);
    return {};
  }
  // A submovement once begun is finished; a new command waits while the arm goes the right way.
  if (state->model.submovement_ticks == 0 && lets_go(interface, want, *state)) return {};
  if (config_.model != OperatorModel::kSubmovement) {
    return drawn_command(interface, active, want, state, rng);
  }
  const SmallVec c =
      submovement_.command(active, want, interface.speeds(), hesitation_, &state->model, rng);
  const double deflection = c.norm();
  if (deflection <= 0.0) return {};
  if (interface.proportional()) {
    const OperatorParams& p = config_.params;
    if (p.rim_push > 0.0 && rng.bernoulli(p.rim_push)) {
      return interface.move_signal(active, rim_command(c / deflection, p.rim_gain, rng));
    }
    return interface.move_signal(active, c);
  }
  // On/off input: pulses whose duty is the deflection.
  state->pulse_accumulator += deflection;
  if (state->pulse_accumulator < 1.0) return {};
  state->pulse_accumulator -= 1.0;
  return interface.move_signal(active, c / deflection);
}

bool SimulatedOperator::lets_go(const ControlInterface& interface, const Twist& want,
                                const OperatorState& state) const {
  const double angle_limit = config_.params.release_angle_rad;
  const Vec3 wanted = want.head<3>();
  if (angle_limit <= 0.0 || release_window_ticks_ == 0 || wanted.isZero(0.0)) return false;
  const Vec3 moved = state.seen.delayed(delay_ticks_).position -
                     state.seen.delayed(delay_ticks_ + release_window_ticks_).position;
  const double window_s = clock_.time(static_cast<std::int64_t>(release_window_ticks_));
  if (moved.norm() < 0.5 * interface.speeds().max_linear * window_s) return false;
  return std::atan2(moved.cross(wanted).norm(), moved.dot(wanted)) <= angle_limit;
}

DeviceSignal SimulatedOperator::drawn_command(const ControlInterface& interface, ControlMode active,
                                              const Twist& want, OperatorState* state,
                                              RandomStream& rng) const {
  const OperatorParams& p = config_.params;
  // The wanted twist in the active mode's subspace, in fractions of full speed.
  const TwistMask mask = twist_mask(active);
  const InterfaceSpeeds& speeds = interface.speeds();
  SmallVec c(subspace_dimension(active));
  int k = 0;
  for (int i = 0; i < 6; ++i) {
    if (!mask[static_cast<std::size_t>(i)]) continue;
    const double full = i < 3 ? speeds.max_linear : speeds.max_angular;
    c[k++] = p.gain_per_s * want[i] / full;
  }
  const bool one_axis = interface.proportional() && hesitation_.one_axis_enabled() && c.size() > 1;
  if (one_axis) hesitation_.one_axis(&c);
  const double magnitude = c.norm();
  if (magnitude <= 0.0) return {};
  double deflection = std::min(1.0, magnitude);
  if (p.magnitude_noise_sd > 0.0) {
    deflection = std::clamp(deflection * (1.0 + p.magnitude_noise_sd * rng.normal()), 0.0, 1.0);
  }
  // Pushed to the rim, whatever the wanted speed and the magnitude noise.
  const bool at_rim = interface.proportional() && p.rim_push > 0.0 && rng.bernoulli(p.rim_push);
  if (!interface.proportional()) {
    // On/off input: pulses whose duty is the deflection.
    state->pulse_accumulator += deflection;
    if (state->pulse_accumulator < 1.0) return {};
    state->pulse_accumulator -= 1.0;
  }
  if (deflection <= 0.0) return {};
  // One axis at a time: the direction is drawn on the pushed axis alone.
  Eigen::Index axis = 0;
  if (one_axis) c.cwiseAbs().maxCoeff(&axis);
  const SmallVec mean =
      one_axis ? SmallVec::Constant(1, c[axis] / magnitude) : SmallVec(c / magnitude);
  const SmallVec drawn = config_.model == OperatorModel::kCorrelated
                             ? correlated_.apply(mean, state->model.direction_error)
                             : sample_boltzmann_direction(mean, p.beta_true, rng);
  SmallVec direction = drawn;
  if (one_axis) {
    direction = SmallVec::Zero(c.size());
    direction[axis] = drawn[0];
  }
  if (at_rim) return interface.move_signal(active, rim_command(direction, p.rim_gain, rng));
  // A gamepad's axes saturate separately: the push is measured on the largest axis.
  if (p.square_gate != 0.0 && interface.proportional()) {
    const double largest = direction.cwiseAbs().maxCoeff();
    if (largest > 0.0) direction /= largest;
  }
  return interface.move_signal(active, deflection * direction);
}

}  // namespace telos::models
