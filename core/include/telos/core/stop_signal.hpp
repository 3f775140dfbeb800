#pragma once
// A polite stop for every long-running command. While a `StopSignal` is installed, the stop
// signals it names no longer end the process: the handler only stores the signal's number (a
// lock-free atomic store, the one thing an async-signal handler may safely do), and the command
// polls it where stopping is safe:
//
//   * `telos hil` reads it at the start of every paced tick, sends the arm its stop commands and
//     writes complete output files (policy `kHardware`: SIGINT, SIGTERM, SIGHUP; the first
//     signal is kept, later ones are ignored so that nothing cuts the stop sequence short);
//   * `telos sweep` and `telos study` read it between trials, finish the trials already running
//     and store them (policy `kBatch`: SIGINT, SIGTERM; a second signal ends the process the
//     ordinary way, for a user who does not want to wait).
//
// Either way the command exits with `exit_code_for_signal` (128 + the number, as a shell
// reports a process killed by that signal: SIGINT 130, SIGTERM 143, SIGHUP 129).

#include <atomic>
#include <csignal>

namespace telos::core {

/// The process exit code of a run ended by signal `signal_number`: 128 + the number.
[[nodiscard]] constexpr int exit_code_for_signal(int signal_number) { return 128 + signal_number; }

/// Which signals stop a command, and what a second one does.
enum class StopPolicy {
  kHardware,  ///< SIGINT, SIGTERM, SIGHUP; later signals are ignored; blocking calls return EINTR.
  kBatch,     ///< SIGINT, SIGTERM; a second signal takes its default action; calls restart.
};

/// Installs the handlers of its policy for its lifetime; the previous handlers come back on
/// destruction. The flag is process-wide, as signals are: one instance at a time per process
/// (a second one aborts).
class StopSignal {
 public:
  explicit StopSignal(StopPolicy policy);
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// The number of the first stop signal received since installation, 0 while none came.
  [[nodiscard]] static int received() { return flag().load(std::memory_order_relaxed); }
  /// True once a stop signal arrived.
  [[nodiscard]] static bool requested() { return received() != 0; }
  /// `exit_code_for_signal(received())`, or 0 while no signal came.
  [[nodiscard]] static int exit_code() {
    const int n = received();
    return n == 0 ? 0 : exit_code_for_signal(n);
  }
  /// The flag the handler writes, for loops that take a pointer to it.
  [[nodiscard]] static const std::atomic<int>& flag();

 private:
  static constexpr int kMaxSignals = 3;
  int count_ = 0;
  int signals_[kMaxSignals] = {};
  struct sigaction previous_[kMaxSignals];
};

}  // namespace telos::core
