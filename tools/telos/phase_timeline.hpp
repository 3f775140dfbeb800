#pragma once
// `--timing`: the monotonic timestamps of a process's phases (exec, main, scenario loaded, …),
// printed on stderr so that a benchmark which spawns the real binary can measure how long it
// takes from `exec` to the first tick (bench/startup_bench.cpp, docs/performance.md).

#include <cstdint>
#include <cstdio>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "telos/core/trace_sink.hpp"

namespace telos::cli {

/// CLOCK_MONOTONIC now, in nanoseconds: the same clock in every process of the machine, so a
/// parent's stamp before it spawns telos and telos's own stamps compare directly.
[[nodiscard]] std::int64_t monotonic_ns();

/// The CPU time this process has used so far (every thread, user and system, from its `exec`:
/// CLOCK_PROCESS_CPUTIME_ID), in nanoseconds. Unlike wall time it does not grow when other
/// processes hold the cores.
[[nodiscard]] std::int64_t process_cpu_ns();

/// The page faults this process has taken so far (minor and major, `getrusage`). On a virtual
/// machine whose page tables the hypervisor shadows, each costs about as much as thousands of
/// instructions: the count says where start-up time goes when the wall clock is too noisy to.
[[nodiscard]] std::int64_t process_page_faults();

/// Records the moment `main` was entered; `main` calls it before anything else. Everything
/// before it (the dynamic loader, relocations, static initialisers) is the time from `exec`.
void mark_main_entered();

/// The stamps of one command's phases, each taken by `mark`, printed by `print`.
class PhaseTimeline {
 public:
  /// Stamps `event` (a short name without spaces that outlives the timeline, e.g. a literal).
  void mark(std::string_view event) {
    mark_at(event, monotonic_ns(), process_cpu_ns(), process_page_faults());
  }
  /// Records `event` at `ns`, `cpu_ns` and `faults` (`monotonic_ns()`, `process_cpu_ns()`,
  /// `process_page_faults()` taken earlier).
  void mark_at(std::string_view event, std::int64_t ns, std::int64_t cpu_ns, std::int64_t faults);

  /// Writes one line per stamp to `out`, first the process's start as the kernel recorded it
  /// (`/proc/self/stat` field 22, in steps of 1/CLK_TCK s, usually 10 ms; CPU time 0) and the
  /// entry of `main`, then every `mark` in order:
  ///
  ///     telos timing: <event> <monotonic, s> s cpu <CPU time, s> s faults <n> (<note>)
  ///
  /// with CLOCK_MONOTONIC and the process's CPU time in seconds with 9 decimals, and the page
  /// faults taken so far; the note says how far after `main` the stamp is.
  void print(std::FILE* out) const;

 private:
  struct Mark {
    std::string_view event;
    std::int64_t ns;
    std::int64_t cpu_ns;
    std::int64_t faults;
  };
  std::vector<Mark> marks_;
};

/// A trace sink that passes every call on to `inner` (if any) and stamps `first-tick` when the
/// first row arrives (the end of the first tick: the recorder is the tick's last phase) and
/// `last-tick` when the trace ends (right after the last tick's row). Nothing is stamped per row
/// after the first, so the ticks cost what they cost without it.
class TimedTraceSink final : public TraceSink {
 public:
  /// @pre `timeline` outlives this sink; `inner` may be null (no trace is written).
  TimedTraceSink(TraceSink* inner, PhaseTimeline* timeline) : inner_(inner), timeline_(timeline) {}
  void begin(std::span<const TraceColumn> columns) override;
  void write_row(std::span<const TraceValue> row) override;
  void end() override;

 private:
  TraceSink* inner_;
  PhaseTimeline* timeline_;
  bool first_ = true;
};

}  // namespace telos::cli
