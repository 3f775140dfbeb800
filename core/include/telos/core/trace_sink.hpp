#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "telos/core/format_double.hpp"  // trace cells are written with it

namespace telos {

/// One column of a trace, declared by the component that fills it.
struct TraceColumn {
  std::string name;         ///< CSV header, unique within a trace
  std::string unit;         ///< SI unit, or "" for labels and pure numbers
  std::string description;  ///< one line, for the README's column table
};

/// One cell: a number, an integer, or a label. A label must outlive the row that holds it
/// (goal and mode names live in the scenario, which outlives the run).
using TraceValue = std::variant<std::monostate, double, std::int64_t, std::string_view>;

/// Where a run's per-tick rows go. The kernel calls `begin` once with every column, then
/// `write_row` once per recorded tick with exactly that many cells, then `end`.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  virtual void begin(std::span<const TraceColumn> columns) = 0;
  virtual void write_row(std::span<const TraceValue> row) = 0;
  /// Flushes; after `end` no more rows arrive.
  virtual void end() {}
};

}  // namespace telos
