#pragma once
// Running a helper program (a Python script of tools/) from a command and waiting for it.

#include <string>
#include <vector>

namespace telos::cli {

/// Runs `argv[0]` (a path, not searched in PATH) with `argv` and the current environment, after
/// flushing stdout and stderr so that its output follows ours, and waits for it.
/// @return its exit status; 128 + the signal's number when a signal ended it; -1 when it could
/// not be started.
[[nodiscard]] int run_and_wait(std::vector<std::string> argv);

}  // namespace telos::cli
