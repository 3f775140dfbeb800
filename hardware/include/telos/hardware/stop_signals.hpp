#pragma once

#include <atomic>
#include <csignal>

namespace telos::hardware {

/// The process exit code of a run ended by signal `signal_number`: 128 + the number, as a shell
/// reports a process killed by it (SIGINT 130, SIGTERM 143, SIGHUP 129).
[[nodiscard]] constexpr int exit_code_for_signal(int signal_number) { return 128 + signal_number; }

/// While alive, SIGINT, SIGTERM and SIGHUP no longer end the process: the handler only stores
/// the signal's number (an async-signal-safe, lock-free atomic store; no other work), and the
/// paced loop reads it at the start of every tick and ends the run with its stop commands. The
/// previous handlers come back on destruction. One instance at a time per process.
class StopSignals {
 public:
  /// Installs the handlers. @pre no other `StopSignals` is alive (aborts otherwise).
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The number of the first stop signal received, 0 while none came.
  [[nodiscard]] int received() const { return flag().load(std::memory_order_relaxed); }
  /// The flag the handler writes, for `HilRunOptions::stop_signal`.
  [[nodiscard]] static const std::atomic<int>& flag();

 private:
  struct sigaction previous_[3];
};

}  // namespace telos::hardware
