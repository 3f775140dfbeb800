#include "telos/scenarios/hil_trial.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "telos/core/input_error.hpp"

namespace telos::scenarios {
namespace {

Joints joints_of(const hardware::StatePacket& state) {
  return Eigen::Map<const Joints>(state.joint_angle.data());
}

}  // namespace

HilTrial::HilTrial(const Scenario& scenario, HilTrialOptions options, std::uint64_t seed)
    : sim_(scenario, SimulationOptions{.integrate = false}),
      options_(options),
      seed_(seed),
      ctx_(sim_.make_context(seed)) {}

void HilTrial::prepare(const hardware::StatePacket& first) {
  const Scenario& s = sim_.scenario();
  const Joints q = joints_of(first);
  const double distance = distance_to_start(s, q);
  if (distance <= options_.move.start_tolerance_rad) return;
  if (!options_.move_to_start) {
    std::array<char, 200> text{};
    std::snprintf(text.data(), text.size(),
                  "robot.start: the arm is %.3f rad from the start (more than %.3f rad) and "
                  "--no-move-to-start was given; move it there first",
                  distance, options_.move.start_tolerance_rad);
    throw InputError(InputLocation(s.source), text.data());
  }
  move_.emplace(MoveToStart::plan(s, {q, first.gripper}, options_.move));
}

std::int64_t HilTrial::max_loop_ticks() const {
  std::int64_t move = 0;
  if (move_) {
    const double budget_s = move_->duration_s() + options_.move.settle_s;
    move = static_cast<std::int64_t>(std::ceil(budget_s / sim_.scenario().trial.dt_s)) + 2;
  }
  return move + options_.trial_ticks + 1;
}

hardware::HilCommand HilTrial::step(const hardware::HilTickInput& in,
                                    const models::DeviceSignal* signal, TraceSink* trace) {
  if (in_trial() || !move_) {
    if (!in_trial()) trial_start_ = in.tick;
    return trial_step(in, signal, trace);
  }
  const std::int64_t k = in.tick;  // the move begins at the first paced tick
  const Joints q = joints_of(*in.state);
  hardware::HilCommand cmd;
  if (move_->arrived(k, q)) {
    trial_start_ = in.tick;
    return trial_step(in, signal, trace);
  }
  ++move_ticks_;
  if (move_->timed_out(k)) {
    cmd.verdict = hardware::HilCommand::Verdict::kFail;
    cmd.message = "the arm did not reach robot.start within " +
                  std::to_string(move_->duration_s() + options_.move.settle_s) + " s";
    return cmd;
  }
  const Joints qd = move_->command(k, q);
  for (int j = 0; j < 6; ++j) cmd.velocity[static_cast<std::size_t>(j)] = qd[j];
  return cmd;
}

hardware::HilCommand HilTrial::trial_step(const hardware::HilTickInput& in,
                                          const models::DeviceSignal* signal, TraceSink* trace) {
  hardware::HilCommand cmd;
  if (ctx_.tick() >= options_.trial_ticks) {
    cmd.verdict = hardware::HilCommand::Verdict::kFinish;  // zero velocity, then the stops
    return cmd;
  }
  // Set-up of this tick's plant state: the measured arm (the robot moved it, not the kernel).
  SimState& state = ctx_.mutable_state();
  state.arm.q = joints_of(*in.state);
  state.arm.gripper = in.state->gripper;
  state.world.set_state(state.arm);
  if (signal != nullptr) state.external_signal = *signal;
  status_ = sim_.kernel().step(ctx_, trace);
  if (status_.kind == KernelStatus::Kind::kFailed) {
    cmd.verdict = hardware::HilCommand::Verdict::kFail;
    cmd.message = status_.message;
    return cmd;
  }
  const auto& jc = ctx_.state().joint_command;
  for (int j = 0; j < 6; ++j) cmd.velocity[static_cast<std::size_t>(j)] = jc.qdot[j];
  cmd.gripper_rate = jc.gripper_rate;
  if (status_.kind == KernelStatus::Kind::kReachedTermination) {
    cmd.verdict = hardware::HilCommand::Verdict::kFinish;
    cmd.message = status_.message;
  }
  return cmd;
}

}  // namespace telos::scenarios
