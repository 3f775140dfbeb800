#pragma once
// A polite stop for long batch commands (`telos sweep`, `telos study`): while a `StopSignal` is
// installed, the first SIGINT or SIGTERM only sets a flag that the runners poll between trials,
// so the trials already running finish and are stored (one transaction each batch: no
// half-written rows) before the command exits with 128 + the signal's number (130 for SIGINT).
// The handler then restores the default action, so a second signal ends the process at once.

#include <atomic>

namespace telos::scenarios {

/// Installs the handlers for its lifetime (one at a time per process; the previous handlers
/// come back when it is destroyed). The flag is process-wide, as signals are.
class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// True once SIGINT or SIGTERM arrived while a `StopSignal` was installed.
  [[nodiscard]] static bool requested();
  /// The signal that asked to stop (SIGINT or SIGTERM), 0 when none did.
  [[nodiscard]] static int signal_number();
  /// The exit code that reports the stop: 128 + `signal_number()` (130 for SIGINT), 0 when none.
  [[nodiscard]] static int exit_code();
};

}  // namespace telos::scenarios
