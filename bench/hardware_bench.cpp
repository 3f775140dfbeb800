// Tick lateness of the HIL pacer at 100 Hz, idle and with the other core busy, plus the cost of
// encoding and parsing packets.
//
//   build/release/bench/hardware_bench [--duration_s=60] [--realtime] [--benchmark_filter=...]
//
// Lateness is reported in µs as counters (p50, p99, max) with the overrun count (ticks starting
// more than 1 ms late) and ticks lost. Numbers from a shared machine are noisy.
#include <benchmark/benchmark.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "telos/hardware/pacer.hpp"
#include "telos/hardware/protocol.hpp"
#include "telos/hardware/realtime.hpp"
#include "telos/hardware/state_check.hpp"
#include "telos/models/robot/home_pose.hpp"

namespace {

double g_duration_s = 60.0;
bool g_realtime = false;

void pin_to(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort
}

void run_pacer(benchmark::State& state, bool loaded) {
  const int cpus = static_cast<int>(std::thread::hardware_concurrency());
  std::atomic<bool> stop{false};
  std::thread load;
  if (loaded) {
    load = std::thread([&] {
      if (cpus > 1) pin_to(1);
      volatile double x = 1.0;
      while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
  }
  if (cpus > 1) pin_to(0);
  if (g_realtime) {
    const auto rt = telos::hardware::request_realtime();
    if (!rt.message.empty()) state.SkipWithError(rt.message.c_str());
  }
  for (auto _ : state) {
    telos::hardware::Pacer pacer(
        {.dt_s = 0.01, .overrun_threshold_s = 0.001, .max_ticks_behind = std::int64_t{1} << 40});
    const auto ticks = static_cast<std::int64_t>(g_duration_s * 100.0);
    for (std::int64_t i = 0; i <= ticks; ++i) benchmark::DoNotOptimize(pacer.next());
    const telos::hardware::TimingReport r = pacer.report();
    state.SetIterationTime(static_cast<double>(ticks) * 0.01);
    state.counters["ticks"] = static_cast<double>(r.ticks);
    state.counters["p50_us"] = r.lateness.p50_s * 1e6;
    state.counters["p99_us"] = r.lateness.p99_s * 1e6;
    state.counters["max_us"] = r.lateness.max_s * 1e6;
    state.counters["overruns"] = static_cast<double>(r.overruns);
    state.counters["lost"] = static_cast<double>(r.slip);
  }
  stop = true;
  if (load.joinable()) load.join();
}

void BM_PacerLateness100HzIdle(benchmark::State& state) { run_pacer(state, false); }
void BM_PacerLateness100HzOtherCoreLoaded(benchmark::State& state) { run_pacer(state, true); }
BENCHMARK(BM_PacerLateness100HzIdle)->Iterations(1)->UseManualTime()->Unit(benchmark::kSecond);
BENCHMARK(BM_PacerLateness100HzOtherCoreLoaded)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

void BM_EncodeAndParseCommand(benchmark::State& state) {
  telos::hardware::CommandPacket p;
  p.sequence = 1;
  p.velocity = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  for (auto _ : state) {
    ++p.sequence;
    const auto bytes = telos::hardware::encode_command(p);
    benchmark::DoNotOptimize(telos::hardware::parse_command(bytes));
  }
}
BENCHMARK(BM_EncodeAndParseCommand);

void BM_ParseState(benchmark::State& state) {
  telos::hardware::StatePacket s;
  s.sequence = 1;
  const auto bytes = telos::hardware::encode_state(s);
  for (auto _ : state) benchmark::DoNotOptimize(telos::hardware::parse_state(bytes));
}
BENCHMARK(BM_ParseState);

// What the bad-state check adds to every HIL tick: the ranges of one fresh state.
void BM_CheckState(benchmark::State& state) {
  telos::hardware::StatePacket s;
  s.sequence = 1;
  s.joint_angle = telos::models::kHomePose;
  const telos::hardware::StateRanges ranges;
  for (auto _ : state) benchmark::DoNotOptimize(telos::hardware::check_state(s, ranges));
}
BENCHMARK(BM_CheckState);

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    constexpr const char* kFlag = "--duration_s=";
    if (std::strncmp(argv[i], kFlag, std::strlen(kFlag)) == 0) {
      g_duration_s = std::atof(argv[i] + std::strlen(kFlag));
      if (!(g_duration_s > 0.0)) {
        std::fprintf(stderr, "hardware_bench: --duration_s must be > 0\n");
        return 2;
      }
    } else if (std::strcmp(argv[i], "--realtime") == 0) {
      g_realtime = true;
    } else {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
