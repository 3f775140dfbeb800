#pragma once
// Running a helper program (a Python script of tools/) from a command and waiting for it, or
// continuing the command in another program of the telos tools.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace telos::cli {

/// Runs `argv[0]` (a path, not searched in PATH) with `argv` and the current environment, after
/// flushing stdout and stderr so that its output follows ours, and waits for it.
/// @return its exit status; 128 + the signal's number when a signal ended it; -1 when it could
/// not be started.
[[nodiscard]] int run_and_wait(std::vector<std::string> argv);

/// `name` in the folder of the running executable (`/proc/self/exe`): the build puts the telos
/// programs side by side (build/<preset>/tools/) and `cmake --install` does too (<prefix>/bin).
[[nodiscard]] std::filesystem::path sibling_program(std::string_view name);

/// Replaces this process by `argv[0]` (a path) with `argv` and the current environment (`execv`:
/// the same process id, so a launcher such as mpirun still sees its own child), after flushing
/// stdout and stderr. Returns only when the program could not be started: why (strerror).
[[nodiscard]] std::string exec_program(std::vector<std::string> argv);

/// Continues this command line in `program`, a sibling program of the telos tools
/// (`sibling_program`), by `exec_program`: for a command whose backend only that program links
/// (MPI, ROS 1), so that `telos` itself never loads it. Returns only by throwing
/// `telos::InputError`: `missing` (naming `where`) when the program is not there, else why it
/// could not start.
[[noreturn]] void hand_over(std::string_view program, const std::string& where,
                            const std::string& missing);

}  // namespace telos::cli
