#include "telos/core/memory_trace_sink.hpp"

#include "telos/core/check.hpp"

namespace telos {

std::string format_cell(const TraceValue& value) {
  if (const auto* d = std::get_if<double>(&value)) return format_double(*d);
  if (const auto* n = std::get_if<std::int64_t>(&value)) return std::to_string(*n);
  if (const auto* s = std::get_if<std::string_view>(&value)) return std::string(*s);
  return "";
}

void MemoryTraceSink::begin(std::span<const TraceColumn> columns) {
  columns_.assign(columns.begin(), columns.end());
  rows_.clear();
}

void MemoryTraceSink::write_row(std::span<const TraceValue> row) {
  TELOS_CHECK(row.size() == columns_.size(), "trace row width differs from its header");
  auto& out = rows_.emplace_back();
  out.reserve(row.size());
  for (const auto& cell : row) out.push_back(format_cell(cell));
}

std::size_t MemoryTraceSink::column(std::string_view name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  TELOS_CHECK(false, "no such trace column");
  return 0;
}

}  // namespace telos
