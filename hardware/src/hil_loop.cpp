#include "telos/hardware/hil_loop.hpp"

#include <array>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>

namespace telos::hardware {

HilSession::HilSession(Pacer& pacer, Bridge& bridge, const HilRunOptions& options)
    : pacer_(&pacer), bridge_(&bridge), options_(&options) {}

const HilTickInput* HilSession::begin_tick() {
  if (held_) {
    held_ = false;
    return &input_;
  }
  Bridge& bridge = *bridge_;
  const std::array<double, 6> zero{};
  for (;;) {
    const TickSlot slot = pacer_->next();
    if (slot.stop) {
      bridge.note_fault(HilFault::kFellBehind);
      bridge.finish(kernel_tick_, HilStop::kFellBehind);
      result_.message = "lost " + std::to_string(slot.slip) + " ticks (limit " +
                        std::to_string(pacer_->options().max_ticks_behind) + ")";
      return nullptr;
    }
    if (options_->stop_signal != nullptr) {
      const int signal = options_->stop_signal->load(std::memory_order_relaxed);
      if (signal != 0) {
        result_.signal = signal;
        result_.message = "signal " + std::to_string(signal);
        bridge.finish(kernel_tick_, HilStop::kInterrupted);
        return nullptr;
      }
    }
    const bool handshake = !bridge.latest_state().has_value();
    const std::optional<StatePacket> fresh = bridge.begin_tick(handshake ? -1 : kernel_tick_);
    if (bridge.stop() != HilStop::kRunning) {
      bridge.finish(kernel_tick_, bridge.stop());
      return nullptr;
    }
    if (!bridge.latest_state()) {
      ++result_.handshake_ticks;
      bridge.send(-1, zero, 0.0);
      continue;  // no state yet: the tick is not due until one came
    }
    if (kernel_tick_ >= options_->max_ticks) {
      bridge.finish(kernel_tick_, HilStop::kCompleted);
      return nullptr;
    }
    input_.tick = kernel_tick_;
    input_.state = &*bridge.latest_state();
    input_.fresh = fresh.has_value();
    input_.lateness_s = slot.lateness_s;
    in_tick_ = true;
    return &input_;
  }
}

MonitorDecision HilSession::end_tick(const HilCommand& command) {
  in_tick_ = false;
  const std::int64_t tick = kernel_tick_++;
  if (command.verdict == HilCommand::Verdict::kFail) {
    result_.message = command.message;
    bridge_->finish(tick, HilStop::kControllerFailed);
    return MonitorDecision::kStop;
  }
  bridge_->send(tick, command.velocity, command.gripper_rate);
  if (command.verdict == HilCommand::Verdict::kFinish) {
    complete(command.message);
    return MonitorDecision::kStop;
  }
  return MonitorDecision::kContinue;
}

void HilSession::complete(std::string message) {
  if (!message.empty()) result_.message = std::move(message);
  bridge_->finish(kernel_tick_, HilStop::kCompleted);
}

void HilSession::fail(std::string message) {
  // Whatever failed inside a tick, the arm is stopped before anything else happens.
  bridge_->finish(kernel_tick_, HilStop::kControllerFailed);
  result_.message = std::move(message);
  if (in_tick_) ++kernel_tick_;  // the tick that threw ran, in part
  in_tick_ = false;
}

HilResult HilSession::result() {
  Bridge& bridge = *bridge_;
  HilResult result = result_;
  result.stop = bridge.stop();
  result.kernel_ticks = kernel_tick_;
  result.timing = pacer_->report();
  result.bridge = bridge.report();
  result.link = bridge.link().counters();
  result.overrun_fault_fraction = options_->overrun_fault_fraction;
  result.overrun_fault =
      result.timing.overruns > 0 &&
      static_cast<double>(result.timing.overruns) >
          options_->overrun_fault_fraction * static_cast<double>(result.timing.ticks);
  if (result.overrun_fault) bridge.note_fault(HilFault::kOverrun);
  for (int i = 0; i < kHilFaultCount; ++i) {
    if (bridge.has_fault(static_cast<HilFault>(i))) {
      result.faults.emplace_back(hil_fault_name(static_cast<HilFault>(i)));
    }
  }
  if (result.stop == HilStop::kBadState) {
    result.message = bridge.bad_state().describe(bridge.options().state_ranges);
  }
  if (result.message.empty() && result.stop != HilStop::kCompleted) {
    result.message =
        "after " + std::to_string(result.bridge.max_ticks_without_state) + " ticks without state";
  }
  return result;
}

HilResult run_hil(Pacer& pacer, Bridge& bridge, const HilRunOptions& options, const HilStep& step) {
  HilSession session(pacer, bridge, options);
  try {
    while (const HilTickInput* in = session.begin_tick()) {
      if (session.end_tick(step(*in)) == MonitorDecision::kStop) break;
    }
  } catch (const std::exception& e) {
    session.fail(e.what());
  }
  return session.result();
}

std::optional<StatePacket> await_first_state(Pacer& pacer, Bridge& bridge,
                                             const HilRunOptions& options,
                                             std::int64_t* handshake_ticks) {
  const std::array<double, 6> zero{};
  std::int64_t ticks = 0;
  while (!bridge.latest_state() && bridge.stop() == HilStop::kRunning) {
    if (pacer.next().stop) break;
    if (options.stop_signal != nullptr && options.stop_signal->load() != 0) break;
    (void)bridge.begin_tick(-1);
    if (bridge.latest_state() || bridge.stop() != HilStop::kRunning) break;
    ++ticks;
    bridge.send(-1, zero, 0.0);
  }
  if (handshake_ticks != nullptr) *handshake_ticks = ticks;
  return bridge.latest_state();
}

std::string HilResult::status_text() const {
  std::string s(hil_stop_name(stop));
  if (!message.empty()) s += " (" + message + ")";
  if (!faults.empty()) {
    s += "; faults:";
    for (std::size_t i = 0; i < faults.size(); ++i) s += (i == 0 ? " " : ", ") + faults[i];
  }
  return s;
}

std::string HilResult::overrun_text() const {
  std::array<char, 160> text{};
  std::snprintf(text.data(), text.size(),
                "%lld overruns (> %g ms late) of %lld ticks, %s the %g %% allowed",
                static_cast<long long>(timing.overruns), timing.overrun_threshold_s * 1e3,
                static_cast<long long>(timing.ticks), overrun_fault ? "more than" : "within",
                overrun_fault_fraction * 100.0);
  return text.data();
}

std::string HilResult::to_json() const {
  nlohmann::json j;
  j["status"] = std::string(hil_stop_name(stop));
  j["message"] = message;
  j["faults"] = faults;
  j["kernel_ticks"] = kernel_ticks;
  j["move_ticks"] = move_ticks;
  j["handshake_ticks"] = handshake_ticks;
  j["timing"] = {{"dt_s", timing.dt_s},
                 {"ticks", timing.ticks},
                 {"overruns", timing.overruns},
                 {"overrun_threshold_s", timing.overrun_threshold_s},
                 {"overrun_fault_fraction", overrun_fault_fraction},
                 {"overrun_fault", overrun_fault},
                 {"ticks_lost", timing.slip},
                 {"max_ticks_behind", timing.max_ticks_behind},
                 {"fell_behind", timing.fell_behind},
                 {"lateness_p50_s", timing.lateness.p50_s},
                 {"lateness_p99_s", timing.lateness.p99_s},
                 {"lateness_max_s", timing.lateness.max_s},
                 {"lateness_mean_s", timing.lateness.mean_s}};
  j["commands"] = {{"sent", bridge.commands},         {"clamped", bridge.clamped},
                   {"non_finite", bridge.non_finite}, {"stop", bridge.stop_commands},
                   {"send_errors", link.send_errors}, {"refused", link.refused}};
  j["states"] = {{"datagrams", link.states.datagrams},
                 {"accepted", link.states.accepted},
                 {"lost", link.states.lost},
                 {"duplicates", link.states.duplicates},
                 {"out_of_order", link.states.out_of_order},
                 {"malformed", link.states.malformed_total},
                 {"ticks_without_state", bridge.ticks_without_state},
                 {"max_ticks_without_state", bridge.max_ticks_without_state},
                 {"max_age_ticks", bridge.max_state_age_ticks},
                 {"watchdog_states", bridge.watchdog_states}};
  return j.dump();
}

}  // namespace telos::hardware
