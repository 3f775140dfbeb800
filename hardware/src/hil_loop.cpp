#include "telos/hardware/hil_loop.hpp"

#include <array>
#include <cstdio>
#include <exception>
#include <nlohmann/json.hpp>

namespace telos::hardware {

namespace {

/// The paced ticks until the run ends; `kernel_tick` counts the ticks the controller ran.
void paced_ticks(Pacer& pacer, Bridge& bridge, const HilRunOptions& options, const HilStep& step,
                 HilResult* result_out, std::int64_t* kernel_tick_out) {
  HilResult& result = *result_out;
  std::int64_t& kernel_tick = *kernel_tick_out;
  const std::array<double, 6> zero{};
  while (true) {
    const TickSlot slot = pacer.next();
    if (slot.stop) {
      bridge.note_fault(HilFault::kFellBehind);
      bridge.finish(kernel_tick, HilStop::kFellBehind);
      result.message = "lost " + std::to_string(slot.slip) + " ticks (limit " +
                       std::to_string(pacer.options().max_ticks_behind) + ")";
      break;
    }
    if (options.stop_signal != nullptr) {
      const int signal = options.stop_signal->load(std::memory_order_relaxed);
      if (signal != 0) {
        result.signal = signal;
        result.message = "signal " + std::to_string(signal);
        bridge.finish(kernel_tick, HilStop::kInterrupted);
        break;
      }
    }
    const bool handshake = !bridge.latest_state().has_value();
    const std::optional<StatePacket> fresh = bridge.begin_tick(handshake ? -1 : kernel_tick);
    if (bridge.stop() != HilStop::kRunning) {
      bridge.finish(kernel_tick, bridge.stop());
      break;
    }
    if (!bridge.latest_state()) {
      ++result.handshake_ticks;
      bridge.send(-1, zero, 0.0);
      continue;
    }
    if (kernel_tick >= options.max_ticks) {
      bridge.finish(kernel_tick, HilStop::kCompleted);
      break;
    }
    HilTickInput in;
    in.tick = kernel_tick;
    in.state = &*bridge.latest_state();
    in.fresh = fresh.has_value();
    in.lateness_s = slot.lateness_s;
    HilCommand cmd = step(in);
    if (cmd.verdict == HilCommand::Verdict::kFail) {
      result.message = std::move(cmd.message);
      bridge.finish(kernel_tick, HilStop::kControllerFailed);
      ++kernel_tick;
      break;
    }
    bridge.send(kernel_tick, cmd.velocity, cmd.gripper_rate);
    ++kernel_tick;
    if (cmd.verdict == HilCommand::Verdict::kFinish) {
      result.message = std::move(cmd.message);
      bridge.finish(kernel_tick, HilStop::kCompleted);
      break;
    }
  }
}

}  // namespace

HilResult run_hil(Pacer& pacer, Bridge& bridge, const HilRunOptions& options, const HilStep& step) {
  HilResult result;
  std::int64_t kernel_tick = 0;
  try {
    paced_ticks(pacer, bridge, options, step, &result, &kernel_tick);
  } catch (const std::exception& e) {
    // Whatever failed inside a tick, the arm is stopped before anything else happens.
    bridge.finish(kernel_tick, HilStop::kControllerFailed);
    result.message = e.what();
    ++kernel_tick;  // the tick that threw ran, in part
  }
  result.stop = bridge.stop();
  result.kernel_ticks = kernel_tick;
  result.timing = pacer.report();
  result.bridge = bridge.report();
  result.link = bridge.link().counters();
  result.overrun_fault_fraction = options.overrun_fault_fraction;
  result.overrun_fault =
      result.timing.overruns > 0 &&
      static_cast<double>(result.timing.overruns) >
          options.overrun_fault_fraction * static_cast<double>(result.timing.ticks);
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
