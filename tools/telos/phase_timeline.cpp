#include "telos/phase_timeline.hpp"

#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>

namespace telos::cli {

namespace {

std::int64_t main_entered_ns = 0;
std::int64_t main_entered_cpu_ns = 0;
std::int64_t main_entered_faults = 0;

std::int64_t clock_ns(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

// The process's start on CLOCK_MONOTONIC: the kernel keeps it in clock ticks since boot
// (CLOCK_BOOTTIME), which differs from CLOCK_MONOTONIC by the time the machine was suspended.
std::optional<std::int64_t> process_start_ns() {
  std::ifstream in("/proc/self/stat");
  const std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Field 2 (the command name) is in parentheses and may hold spaces: count from the last ')'.
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(stat.substr(close + 1));
  std::string field;
  for (int i = 3; i < 22 && fields >> field; ++i) {
  }
  unsigned long long ticks = 0;
  const long hz = sysconf(_SC_CLK_TCK);
  if (!(fields >> ticks) || hz <= 0) return std::nullopt;
  const std::int64_t boot_offset = clock_ns(CLOCK_BOOTTIME) - clock_ns(CLOCK_MONOTONIC);
  const auto since_boot = static_cast<std::int64_t>(ticks) * (1'000'000'000 / hz);
  return since_boot - boot_offset;
}

void print_line(std::FILE* out, std::string_view event, std::int64_t ns, std::int64_t cpu_ns,
                std::int64_t faults, const char* note) {
  std::fprintf(
      out, "telos timing: %.*s %lld.%09lld s cpu %lld.%09lld s faults %lld (%s)\n",
      static_cast<int>(event.size()), event.data(), static_cast<long long>(ns / 1'000'000'000),
      static_cast<long long>(ns % 1'000'000'000), static_cast<long long>(cpu_ns / 1'000'000'000),
      static_cast<long long>(cpu_ns % 1'000'000'000), static_cast<long long>(faults), note);
}

}  // namespace

std::int64_t monotonic_ns() { return clock_ns(CLOCK_MONOTONIC); }

std::int64_t process_cpu_ns() { return clock_ns(CLOCK_PROCESS_CPUTIME_ID); }

std::int64_t process_page_faults() {
  rusage usage{};
  if (::getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<std::int64_t>(usage.ru_minflt) + static_cast<std::int64_t>(usage.ru_majflt);
}

void mark_main_entered() {
  main_entered_ns = monotonic_ns();
  main_entered_cpu_ns = process_cpu_ns();
  main_entered_faults = process_page_faults();
}

void PhaseTimeline::mark_at(std::string_view event, std::int64_t ns, std::int64_t cpu_ns,
                            std::int64_t faults) {
  marks_.push_back({event, ns, cpu_ns, faults});
}

void PhaseTimeline::print(std::FILE* out) const {
  if (const auto start = process_start_ns()) {
    const long hz = sysconf(_SC_CLK_TCK);
    const std::string note =
        "from /proc/self/stat, in steps of " + std::to_string(1000 / hz) + " ms";
    print_line(out, "exec", *start, 0, 0, note.c_str());
  }
  print_line(out, "main", main_entered_ns, main_entered_cpu_ns, main_entered_faults,
             "entry of main");
  for (const auto& m : marks_) {
    const std::string note =
        "+" + std::to_string(static_cast<double>(m.ns - main_entered_ns) / 1e6) + " ms after main";
    print_line(out, m.event, m.ns, m.cpu_ns, m.faults, note.c_str());
  }
  std::fflush(out);
}

void TimedTraceSink::begin(std::span<const TraceColumn> columns) {
  if (inner_ != nullptr) inner_->begin(columns);
}

void TimedTraceSink::write_row(std::span<const TraceValue> row) {
  if (first_) {
    timeline_->mark("first-tick");
    first_ = false;
  }
  if (inner_ != nullptr) inner_->write_row(row);
}

void TimedTraceSink::end() {
  // The kernel ends the trace right after the last tick's row.
  if (!first_) timeline_->mark("last-tick");
  if (inner_ != nullptr) inner_->end();
}

}  // namespace telos::cli
