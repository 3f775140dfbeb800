#pragma once

#include <cstdio>
#include <filesystem>
#include <string>

#include "telos/core/trace_sink.hpp"

namespace telos {

/// Writes a trace as CSV: a header of column names, then one row per tick. Numbers use
/// `format_double`; labels are written as they are (they may not contain ',', '"' or newlines:
/// checked by `begin`/`write_row`, which throw `telos::InputError`).
class CsvTraceWriter final : public TraceSink {
 public:
  /// Opens `path` for writing (truncating). Throws `telos::InputError` if it cannot.
  explicit CsvTraceWriter(const std::filesystem::path& path);
  ~CsvTraceWriter() override;
  CsvTraceWriter(const CsvTraceWriter&) = delete;
  CsvTraceWriter& operator=(const CsvTraceWriter&) = delete;

  void begin(std::span<const TraceColumn> columns) override;
  void write_row(std::span<const TraceValue> row) override;
  void end() override;

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::string line_;  // reused for every row: no allocation once warm
};

}  // namespace telos
