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

/// Records the moment `main` was entered; `main` calls it before anything else. Everything
/// before it (the dynamic loader, relocations, static initialisers) is the time from `exec`.
void mark_main_entered();

/// The stamps of one command's phases, each taken by `mark`, printed by `print`.
class PhaseTimeline {
 public:
  /// Stamps `event` (a short name without spaces that outlives the timeline, e.g. a literal).
  void mark(std::string_view event) { mark_at(event, monotonic_ns()); }
  /// Records `event` at `ns` (a `monotonic_ns()` value taken earlier).
  void mark_at(std::string_view event, std::int64_t ns);

  /// Writes one line per stamp to `out`, first the process's start as the kernel recorded it
  /// (`/proc/self/stat` field 22, in steps of 1/CLK_TCK s, usually 10 ms) and the entry of
  /// `main`, then every `mark` in order:
  ///
  ///     telos timing: <event> <CLOCK_MONOTONIC in s, 9 decimals> s (+<ms after main> ms)
  void print(std::FILE* out) const;

 private:
  std::vector<std::pair<std::string_view, std::int64_t>> marks_;
};

/// A trace sink that passes every call on to `inner` (if any) and stamps `first-tick` when the
/// first row arrives (the end of the first tick: the recorder is the tick's last phase) and, when
/// the trace ends, `last-tick` at the moment the last row arrived.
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
  std::int64_t last_row_ns_ = 0;
};

}  // namespace telos::cli
