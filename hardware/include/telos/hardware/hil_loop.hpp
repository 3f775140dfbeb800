#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "telos/core/kernel.hpp"
#include "telos/hardware/bridge.hpp"
#include "telos/hardware/pacer.hpp"

namespace telos::hardware {

/// What the controller sees at the start of a kernel tick.
struct HilTickInput {
  std::int64_t tick = 0;               ///< kernel tick, from 0 at the first state
  const StatePacket* state = nullptr;  ///< newest accepted state (never null here)
  bool fresh = false;                  ///< `state` arrived during this tick
  double lateness_s = 0.0;             ///< how late this tick started
};

/// What the controller asks for at the end of a kernel tick.
struct HilCommand {
  enum class Verdict : std::uint8_t { kContinue, kFinish, kFail };
  std::array<double, 6> velocity{};  ///< joint rad/s or twist, per `BridgeOptions::mode`
  double gripper_rate = 0.0;
  /// kFinish: send this command, then end the run as completed; kFail: end it as failed, without
  /// sending this command.
  Verdict verdict = Verdict::kContinue;
  std::string message;  ///< why it finished or failed
};

/// One kernel tick's work: read the state, step the kernel, return the command.
using HilStep = std::function<HilCommand(const HilTickInput&)>;

struct HilRunOptions {
  std::int64_t max_ticks = 0;  ///< kernel ticks to run (e.g. duration / dt); the run then completes
  /// Overruns (ticks that started later than the pacer's threshold) are counted; the run lists
  /// the `overrun` fault only when they exceed this fraction of its ticks. A few late ticks are
  /// normal on a desktop kernel and not a fault.
  double overrun_fault_fraction = 0.05;
  /// Read at the start of every paced tick: nonzero (a signal number, see `core::StopSignal`) ends
  /// the run as `kInterrupted` with the stop commands. Null: never.
  const std::atomic<int>* stop_signal = nullptr;
};

/// The outcome of `run_hil`.
struct HilResult {
  HilStop stop = HilStop::kRunning;
  std::string message;               ///< the controller's message, or what the bridge saw
  std::int64_t kernel_ticks = 0;     ///< ticks the controller ran
  std::int64_t handshake_ticks = 0;  ///< paced ticks before the first state arrived
  TimingReport timing;
  BridgeReport bridge;
  LinkCounters link;
  std::vector<std::string> faults;  ///< names of every `HilFault` observed, in enum order
  int signal = 0;                   ///< the stop signal that ended the run (kInterrupted), else 0
  /// Paced ticks the controller spent before its trial began (moving the arm to the start); set
  /// by the caller, who also leaves them out of `kernel_ticks`.
  std::int64_t move_ticks = 0;

  /// Whether the overruns exceeded `HilRunOptions::overrun_fault_fraction` of the ticks.
  bool overrun_fault = false;
  double overrun_fault_fraction = 0.0;  ///< the threshold the run used

  /// One line: "completed" or e.g. "missing-state after 57 ticks; faults: state-loss, …".
  [[nodiscard]] std::string status_text() const;
  /// The timing report and counters as a JSON object (written next to `telos run`'s summary).
  [[nodiscard]] std::string to_json() const;
  /// The overrun count against its threshold, e.g. "3 overruns (> 1 ms late) of 6000 ticks,
  /// within the 5 % allowed".
  [[nodiscard]] std::string overrun_text() const;
};

/// The paced, bridged side of one hardware-in-the-loop run, cut into the two hooks of
/// `Kernel::run` (docs/hardware.md, "One step loop"):
///
///     begin_tick()   the pacing hook: wait for the deadline, read the stop signal, poll the
///                    bridge (zero commands while no state has come: the handshake); null when
///                    the run must end before this tick (the stop commands are sent)
///     end_tick(cmd)  the monitor's half: a failed tick ends the run without its command; else
///                    the command is made safe and sent, and `kFinish` ends the run completed
///     result()       what the run saw
///
/// The wait, the signal and the poll stay before the tick: a tick never runs on a state a fault
/// already rejected, nor after a signal that came during the wait. Allocates nothing per tick.
/// `pacer`, `bridge` and `options` must outlive the session.
class HilSession {
 public:
  HilSession(Pacer& pacer, Bridge& bridge, const HilRunOptions& options);

  /// The next tick's input once it is due, or null when the run ended before it.
  const HilTickInput* begin_tick();
  /// Gives the current tick's input to the next `begin_tick` again, without a wait or a poll
  /// (one phase of a run handing its tick to the next, e.g. the move to the start to the trial).
  void hold() { held_ = true; }
  /// Sends `command` as the current tick's, or ends the run by its verdict.
  MonitorDecision end_tick(const HilCommand& command);
  /// Ends the run as `kCompleted` (the trial's duration or goal): the stop commands go out.
  void complete(std::string message = {});
  /// Ends the run as `kControllerFailed` with `message` (an exception inside a tick).
  void fail(std::string message);
  /// Ticks whose input went to the controller (the current one included once begun).
  [[nodiscard]] std::int64_t ticks() const { return kernel_tick_; }
  /// The run's outcome; call once it ended.
  [[nodiscard]] HilResult result();

 private:
  Pacer* pacer_;
  Bridge* bridge_;
  const HilRunOptions* options_;
  HilResult result_;
  HilTickInput input_;
  std::int64_t kernel_tick_ = 0;
  bool in_tick_ = false;
  bool held_ = false;
};

/// Runs a paced hardware-in-the-loop loop with a plain step function (the transport-level loop
/// the link tests drive; a trial runs `Kernel::run` with a `HilSession` instead), through the
/// same session hooks:
///
///     repeat:
///       slot = pacer.next()                     // sleeps; stop if fell behind
///       if a stop signal came: stop (interrupted)
///       state = bridge.begin_tick(...)          // poll; missing/stale/bad state → stop
///       if no state ever yet: send zero (handshake; the driver learns our address), continue
///       cmd = step({kernel_tick, state, ...})   // the kernel
///       bridge.send(kernel_tick, cmd)           // made safe, then sent
///     until max_ticks, a controller verdict or a fault
///     bridge.finish(...)                        // zero-velocity stop commands, always
///
/// `step` runs on the calling thread. Never throws for link faults; they end the run with a
/// status. An exception from `step` (or the pacer, or the link) ends the run as
/// `kControllerFailed` with the exception's text as the message, after the stop commands: it
/// does not propagate, so the caller still writes its outputs.
HilResult run_hil(Pacer& pacer, Bridge& bridge, const HilRunOptions& options, const HilStep& step);

/// The handshake alone, before `run_hil` (to plan from the arm's measured pose): paced ticks of
/// zero commands until the first state arrives. Returns it, or nothing when the bridge stopped
/// (no driver, a bad state) or a stop signal came; `run_hil` then ends at once with that
/// status. `handshake_ticks`, if given, receives the ticks it took.
std::optional<StatePacket> await_first_state(Pacer& pacer, Bridge& bridge,
                                             const HilRunOptions& options,
                                             std::int64_t* handshake_ticks = nullptr);

}  // namespace telos::hardware
