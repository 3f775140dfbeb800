#pragma once

#include <string>
#include <vector>

#include "telos/core/trace_sink.hpp"

namespace telos {

/// Keeps a trace in memory, every cell rendered as text (labels copied), for tests and for
/// comparing two runs exactly.
class MemoryTraceSink final : public TraceSink {
 public:
  void begin(std::span<const TraceColumn> columns) override;
  void write_row(std::span<const TraceValue> row) override;

  [[nodiscard]] const std::vector<TraceColumn>& columns() const { return columns_; }
  [[nodiscard]] const std::vector<std::vector<std::string>>& rows() const { return rows_; }
  /// The index of column `name`; aborts if there is none.
  [[nodiscard]] std::size_t column(std::string_view name) const;

 private:
  std::vector<TraceColumn> columns_;
  std::vector<std::vector<std::string>> rows_;
};

/// Renders one cell as `CsvTraceWriter` writes it ("" for an empty cell).
[[nodiscard]] std::string format_cell(const TraceValue& value);

}  // namespace telos
