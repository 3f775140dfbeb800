// How soon a trial process starts: the real `telos` binary spawned as a user would run it,
// `telos run SCENARIO --timing --quiet`, timed from just before `posix_spawn` (CLOCK_MONOTONIC in
// this process) to the stamps the child prints on the same clock. The benchmark's time is exec →
// first tick; the counters split it into exec → main (dynamic loader, relocations, static
// initialisers), main → scenario loaded, loaded → plans ready (collision geometry, OMPL
// reference plans) and plans ready → first tick, and give the best iteration and the whole
// process's wall time (to its exit, after the last tick and the outputs). The same split in the
// child's CPU time (`cpu_*`, from its --timing lines) is what to compare on a loaded machine, and
// so are its page faults (`faults_*`, when the binary prints them): on a virtual machine whose
// page tables the hypervisor shadows, each costs about as much as thousands of instructions.
// `TELOS_STARTUP_BINARY=PATH` times the telos at PATH instead of this build's.
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Spawned {
  std::int64_t spawned_ns = 0;  ///< just before posix_spawn
  std::int64_t exited_ns = 0;   ///< after waitpid
  int status = -1;
  std::string stderr_text;
};

// Runs argv with stdout to /dev/null and stderr captured, and waits for it.
Spawned spawn_and_wait(std::vector<std::string> argv) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  int pipe_fds[2];
  Spawned out;
  if (pipe(pipe_fds) != 0) return out;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  pid_t pid = 0;
  out.spawned_ns = monotonic_ns();
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fds[1]);
  if (rc == 0) {
    char buffer[4096];
    ssize_t n = 0;
    while ((n = read(pipe_fds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR)) {
      if (n > 0) out.stderr_text.append(buffer, static_cast<std::size_t>(n));
    }
    while (waitpid(pid, &out.status, 0) < 0 && errno == EINTR) {
    }
    out.exited_ns = monotonic_ns();
  }
  close(pipe_fds[0]);
  return out;
}

std::int64_t parse_ns(const std::string& value) {
  const auto dot = value.find('.');
  if (dot == std::string::npos) return -1;
  return std::stoll(value.substr(0, dot)) * 1'000'000'000 + std::stoll(value.substr(dot + 1, 9));
}

struct Stamp {
  std::int64_t ns = 0;       ///< CLOCK_MONOTONIC
  std::int64_t cpu_ns = 0;   ///< the child's CPU time so far
  std::int64_t faults = -1;  ///< the child's page faults so far (-1: not printed)
};

// "telos timing: <event> <s>.<ns> s cpu <s>.<ns> s [faults <n>] (…)" → event → stamp (older
// builds print no fault count).
std::map<std::string, Stamp> parse_timing(const std::string& text) {
  std::map<std::string, Stamp> stamps;
  std::istringstream lines(text);
  std::string line;
  const std::string prefix = "telos timing: ";
  while (std::getline(lines, line)) {
    if (!line.starts_with(prefix)) continue;
    std::istringstream fields(line.substr(prefix.size()));
    std::string event, value, unit, cpu, cpu_value;
    fields >> event >> value >> unit >> cpu >> cpu_value;
    if (cpu != "cpu") continue;
    Stamp stamp{parse_ns(value), parse_ns(cpu_value)};
    std::string faults_word;
    std::int64_t faults = -1;
    if (fields >> unit >> faults_word >> faults && faults_word == "faults") stamp.faults = faults;
    stamps[event] = stamp;
  }
  return stamps;
}

double ms(std::int64_t ns) { return static_cast<double>(ns) / 1e6; }

/// `warm`: the plans come from an on-disk plan cache (a private one, filled by one untimed run);
/// otherwise every run plans afresh (`--no-plan-cache`).
void BM_StartupToFirstTick(benchmark::State& state, const char* scenario, bool warm) {
  const auto out_dir =
      std::filesystem::temp_directory_path() / ("telos_startup_bench_" + std::to_string(getpid()));
  // $TELOS_STARTUP_BINARY times another build's telos (e.g. before and after a change).
  const char* other = std::getenv("TELOS_STARTUP_BINARY");
  const std::string binary = other != nullptr && *other != '\0' ? other : TELOS_BINARY;
  std::vector<std::string> argv = {
      binary,          "run",     std::string(TELOS_SOURCE_DIR) + "/" + scenario,
      "--timing",      "--quiet", "--out",
      out_dir.string()};
  if (warm) {
    ::setenv("TELOS_PLAN_CACHE", (out_dir / "plans").c_str(), 1);
    if (spawn_and_wait(argv).status != 0) state.SkipWithError("telos run failed");
  } else {
    argv.emplace_back("--no-plan-cache");
  }
  std::map<std::string, double> sums;
  double best = 1e300;
  double best_cpu = 1e300;
  for (auto _ : state) {
    const auto run = spawn_and_wait(argv);
    const auto stamps = parse_timing(run.stderr_text);
    if (run.status != 0 || !stamps.contains("first-tick") || !stamps.contains("main") ||
        !stamps.contains("scenario-loaded") || !stamps.contains("plans-ready")) {
      state.SkipWithError(("telos run failed: " + run.stderr_text).c_str());
      break;
    }
    const auto& main = stamps.at("main");
    const auto& loaded = stamps.at("scenario-loaded");
    const auto& plans = stamps.at("plans-ready");
    const auto& tick = stamps.at("first-tick");
    const double first = ms(tick.ns - run.spawned_ns);
    state.SetIterationTime(first / 1e3);
    best = std::min(best, first);
    best_cpu = std::min(best_cpu, ms(tick.cpu_ns));
    sums["exec_to_main_ms"] += ms(main.ns - run.spawned_ns);
    sums["main_to_loaded_ms"] += ms(loaded.ns - main.ns);
    sums["loaded_to_plans_ms"] += ms(plans.ns - loaded.ns);
    sums["plans_to_first_tick_ms"] += ms(tick.ns - plans.ns);
    sums["process_wall_ms"] += ms(run.exited_ns - run.spawned_ns);
    // CPU time does not grow while other processes hold the cores: the measure to trust on a
    // loaded machine.
    sums["cpu_exec_to_main_ms"] += ms(main.cpu_ns);
    sums["cpu_main_to_loaded_ms"] += ms(loaded.cpu_ns - main.cpu_ns);
    sums["cpu_loaded_to_plans_ms"] += ms(plans.cpu_ns - loaded.cpu_ns);
    sums["cpu_plans_to_first_tick_ms"] += ms(tick.cpu_ns - plans.cpu_ns);
    sums["cpu_exec_to_first_tick_ms"] += ms(tick.cpu_ns);
    if (tick.faults >= 0 && stamps.contains("outputs-written")) {
      const double n_main = static_cast<double>(main.faults);
      sums["faults_exec_to_main"] += n_main;
      sums["faults_main_to_loaded"] += static_cast<double>(loaded.faults) - n_main;
      sums["faults_loaded_to_plans"] += static_cast<double>(plans.faults - loaded.faults);
      sums["faults_plans_to_first_tick"] += static_cast<double>(tick.faults - plans.faults);
      sums["faults_exec_to_first_tick"] += static_cast<double>(tick.faults);
      sums["faults_to_outputs_written"] += static_cast<double>(stamps.at("outputs-written").faults);
    }
  }
  std::filesystem::remove_all(out_dir);
  const auto n = static_cast<double>(state.iterations());
  for (const auto& [name, sum] : sums) state.counters[name] = sum / n;
  state.counters["best_exec_to_first_tick_ms"] = best;
  state.counters["best_cpu_exec_to_first_tick_ms"] = best_cpu;
}
// The default scenario (tools/run-default.sh) and the first paper scene, with the plans from the
// on-disk cache (as every run after the first) and planned afresh.
BENCHMARK_CAPTURE(BM_StartupToFirstTick, task2_joystick, "scenarios/paper/task2-joystick.yaml",
                  true)
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StartupToFirstTick, task2_joystick_no_cache,
                  "scenarios/paper/task2-joystick.yaml", false)
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StartupToFirstTick, scene1_joystick, "scenarios/paper/scene1-joystick.yaml",
                  true)
    ->UseManualTime()
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);

}  // namespace
