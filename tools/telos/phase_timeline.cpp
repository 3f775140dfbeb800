#include "telos/phase_timeline.hpp"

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

void print_line(std::FILE* out, std::string_view event, std::int64_t ns, const char* note) {
  std::fprintf(out, "telos timing: %.*s %lld.%09lld s (%s)\n", static_cast<int>(event.size()),
               event.data(), static_cast<long long>(ns / 1'000'000'000),
               static_cast<long long>(ns % 1'000'000'000), note);
}

}  // namespace

std::int64_t monotonic_ns() { return clock_ns(CLOCK_MONOTONIC); }

void mark_main_entered() { main_entered_ns = monotonic_ns(); }

void PhaseTimeline::mark_at(std::string_view event, std::int64_t ns) {
  marks_.emplace_back(event, ns);
}

void PhaseTimeline::print(std::FILE* out) const {
  if (const auto start = process_start_ns()) {
    const long hz = sysconf(_SC_CLK_TCK);
    const std::string note =
        "from /proc/self/stat, in steps of " + std::to_string(1000 / hz) + " ms";
    print_line(out, "exec", *start, note.c_str());
  }
  print_line(out, "main", main_entered_ns, "entry of main");
  for (const auto& [event, ns] : marks_) {
    const std::string note =
        "+" + std::to_string(static_cast<double>(ns - main_entered_ns) / 1e6) + " ms after main";
    print_line(out, event, ns, note.c_str());
  }
  std::fflush(out);
}

void TimedTraceSink::begin(std::span<const TraceColumn> columns) {
  if (inner_ != nullptr) inner_->begin(columns);
}

void TimedTraceSink::write_row(std::span<const TraceValue> row) {
  last_row_ns_ = monotonic_ns();
  if (first_) {
    timeline_->mark_at("first-tick", last_row_ns_);
    first_ = false;
  }
  if (inner_ != nullptr) inner_->write_row(row);
}

void TimedTraceSink::end() {
  if (!first_) timeline_->mark_at("last-tick", last_row_ns_);
  if (inner_ != nullptr) inner_->end();
}

}  // namespace telos::cli
