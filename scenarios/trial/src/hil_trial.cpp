#include "telos/scenarios/hil_trial.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "telos/core/input_error.hpp"
#include "telos/hardware/device_operator.hpp"

namespace telos::scenarios {
namespace {

Joints joints_of(const hardware::StatePacket& state) {
  return Eigen::Map<const Joints>(state.joint_angle.data());
}

// The measured arm as the plant, and the device (if any) as the operator.
SimulationOptions simulation_options(const ArmMeasurement& measurement,
                                     hardware::InputDevice* device) {
  SimulationOptions o;
  o.plant = [&measurement](const PlantParts& parts) {
    return std::make_unique<const MeasuredArmPlant>(measurement, parts.controller, parts.collision);
  };
  if (device != nullptr) {
    o.make_operator = [device](std::unique_ptr<models::Operator> scenario) {
      return std::make_unique<hardware::DeviceOperator>(*device, std::move(scenario));
    };
  }
  return o;
}

}  // namespace

HilTrial::HilTrial(const Scenario& scenario, HilTrialOptions options, std::uint64_t seed,
                   hardware::InputDevice* device)
    : sim_(scenario, simulation_options(measurement_, device)),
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

hardware::HilCommand HilTrial::step(const hardware::HilTickInput& in, TraceSink* trace) {
  if (!in_trial()) {
    if (std::optional<hardware::HilCommand> cmd = move_step(in)) return *std::move(cmd);
  }
  return trial_step(in, trace);
}

std::optional<hardware::HilCommand> HilTrial::move_step(const hardware::HilTickInput& in) {
  const std::int64_t k = in.tick;  // the move begins at the first paced tick
  const Joints q = joints_of(*in.state);
  if (!move_ || move_->arrived(k, q)) {
    trial_start_ = in.tick;
    return std::nullopt;
  }
  ++move_ticks_;
  hardware::HilCommand cmd;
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

hardware::HilCommand HilTrial::trial_step(const hardware::HilTickInput& in, TraceSink* trace) {
  if (ctx_.tick() >= options_.trial_ticks) {
    hardware::HilCommand cmd;
    cmd.verdict = hardware::HilCommand::Verdict::kFinish;  // zero velocity, then the stops
    return cmd;
  }
  measurement_.state = in.state;
  status_ = sim_.kernel().step(ctx_, trace);
  measurement_.state = nullptr;  // the packet is the loop's, valid for this tick only
  return command_after_tick();
}

hardware::HilCommand HilTrial::command_after_tick() const {
  hardware::HilCommand cmd;
  if (status_.kind == KernelStatus::Kind::kFailed) {
    cmd.verdict = hardware::HilCommand::Verdict::kFail;
    cmd.message = status_.message;
    return cmd;
  }
  const auto& jc = ctx_.state().plant.applied;
  for (int j = 0; j < 6; ++j) cmd.velocity[static_cast<std::size_t>(j)] = jc.qdot[j];
  cmd.gripper_rate = jc.gripper_rate;
  if (status_.kind == KernelStatus::Kind::kReachedTermination) {
    cmd.verdict = hardware::HilCommand::Verdict::kFinish;
    cmd.message = status_.message;
  }
  return cmd;
}

bool HilTrial::approach(hardware::HilSession& session) {
  if (!move_) return true;
  while (const hardware::HilTickInput* in = session.begin_tick()) {
    const std::optional<hardware::HilCommand> cmd = move_step(*in);
    if (!cmd) {
      // The tick that arrived is the trial's first: it runs in the trial's loop.
      session.hold();
      return true;
    }
    if (session.end_tick(*cmd) == MonitorDecision::kStop) return false;
  }
  return false;
}

void HilTrial::run(hardware::HilSession& session, const HilTickHooks& hooks) {
  if (ctx_.tick() >= options_.trial_ticks) {
    session.complete();
    return;
  }
  const hardware::HilTickInput* current = nullptr;
  RunHooks<SimState> loop;
  loop.sink = hooks.trace;
  // The pacing hook: the wait, the stop signal and the bridge's poll; the plant reads the state.
  loop.before_tick = [&](const Context<SimState>&) {
    current = session.begin_tick();
    if (current == nullptr) return MonitorDecision::kStop;
    if (!in_trial()) trial_start_ = current->tick;
    measurement_.state = current->state;
    return MonitorDecision::kContinue;
  };
  // The monitor: the tick's command out, or the run's end (failure, goal, duration).
  loop.monitor = [&](const Context<SimState>& c, const KernelStatus& status) {
    measurement_.state = nullptr;  // the packet is the loop's, valid for this tick only
    status_ = status;
    if (hooks.after_tick) hooks.after_tick(status.tick, c, *current);
    if (session.end_tick(command_after_tick()) == MonitorDecision::kStop) {
      return MonitorDecision::kStop;
    }
    if (c.tick() >= options_.trial_ticks) {
      session.complete();
      return MonitorDecision::kStop;
    }
    return MonitorDecision::kContinue;
  };
  (void)sim_.kernel().run(ctx_, loop);
  measurement_.state = nullptr;
}

HilRunOutcome run_hil_trial(HilTrial& trial, hardware::Bridge& bridge,
                            const HilRunRequest& request) {
  // The handshake first: the move to the start is planned from where the arm is.
  hardware::Pacer handshake(request.pacer);
  std::int64_t handshake_ticks = 0;
  const auto first = hardware::await_first_state(handshake, bridge, request.loop, &handshake_ticks);
  if (first) {
    trial.prepare(*first);  // no driver, a bad state or a signal: the session ends at once
    if (request.prepared) request.prepared(trial);
  }
  hardware::HilRunOptions loop = request.loop;
  loop.max_ticks = trial.max_loop_ticks();
  hardware::Pacer pacer(request.pacer);
  hardware::HilSession session(pacer, bridge, loop);
  TraceSink* trace = request.trace;
  if (trace != nullptr) trial.simulation().kernel().begin_trace(*trace);
  bool input_fault_noted = false;
  HilTickHooks hooks;
  hooks.trace = trace;
  hooks.after_tick = [&](std::int64_t tick, const Context<SimState>& ctx,
                         const hardware::HilTickInput& in) {
    if (request.device != nullptr && request.device->fault() != hardware::InputFault::kNone &&
        !input_fault_noted) {
      bridge.note_fault(hardware::HilFault::kInputDevice);
      input_fault_noted = true;
    }
    if (request.after_tick) request.after_tick(tick, ctx, in);
  };
  try {
    if (trial.approach(session)) trial.run(session, hooks);
  } catch (const std::exception& e) {
    session.fail(e.what());
  }
  if (trace != nullptr) trace->end();
  HilRunOutcome out;
  out.hil = session.result();
  out.hil.handshake_ticks += handshake_ticks;
  out.hil.move_ticks = trial.move_ticks();
  out.hil.kernel_ticks = trial.trial_ticks_run();
  out.result = trial.result();
  out.result.status = hil_trial_status(out.hil, std::move(out.result.status));
  return out;
}

TrialStatus hil_trial_status(const hardware::HilResult& run, TrialStatus trial) {
  switch (run.stop) {
    case hardware::HilStop::kCompleted:
      return trial;
    case hardware::HilStop::kInterrupted:
      return TrialStatus::interrupted();
    case hardware::HilStop::kControllerFailed:
      // An exception inside a tick, or a move to the start that never arrived: the kernel
      // never got to say so.
      if (trial.kind == TrialStatus::Kind::kFailed) return trial;
      return TrialStatus::failed(run.message);
    default:
      return TrialStatus::failed("hil: " + run.status_text());
  }
}

}  // namespace telos::scenarios
