#include "telos/child_process.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "telos/command_registry.hpp"
#include "telos/core/input_error.hpp"

extern char** environ;

namespace telos::cli {

namespace {
// argv as execv and posix_spawn take it, after flushing our output so that the child's follows.
std::vector<char*> c_argv(std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  return args;
}
}  // namespace

int run_and_wait(std::vector<std::string> argv) {
  if (argv.empty()) return -1;
  auto args = c_argv(argv);
  pid_t pid = 0;
  if (posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::filesystem::path sibling_program(std::string_view name) {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return (ec ? std::filesystem::path(".") : self.parent_path()) / name;
}

std::string exec_program(std::vector<std::string> argv) {
  if (argv.empty()) return "no program given";
  auto args = c_argv(argv);
  execv(args[0], args.data());
  return std::strerror(errno);
}

void hand_over(std::string_view program, const std::string& where, const std::string& missing) {
  const auto path = sibling_program(program);
  if (!std::filesystem::exists(path)) throw InputError({where}, missing);
  auto argv = command_line();
  argv.front() = path.string();
  const auto why = exec_program(std::move(argv));
  throw InputError({path.string()}, "cannot start " + std::string(program) + ": " + why);
}

}  // namespace telos::cli
