#include "telos/core/csv_trace_writer.hpp"

#include <cerrno>
#include <cstring>
#include <string_view>

#include "telos/core/check.hpp"
#include "telos/core/input_error.hpp"

namespace telos {

namespace {
void check_label(const std::filesystem::path& path, std::string_view label) {
  if (label.find_first_of(",\"\n\r") != std::string_view::npos) {
    throw InputError({path.string()}, "a trace label may not contain ',', '\"' or a newline: '" +
                                          std::string(label) + "'");
  }
}
}  // namespace

CsvTraceWriter::CsvTraceWriter(const std::filesystem::path& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    throw InputError({path.string()},
                     std::string("cannot open for writing: ") + std::strerror(errno));
  }
  line_.reserve(4096);
}

CsvTraceWriter::~CsvTraceWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvTraceWriter::begin(std::span<const TraceColumn> columns) {
  columns_ = columns.size();
  line_.clear();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    check_label(path_, columns[i].name);
    if (i > 0) line_ += ',';
    line_ += columns[i].name;
  }
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
}

void CsvTraceWriter::write_row(std::span<const TraceValue> row) {
  TELOS_CHECK(row.size() == columns_, "trace row width differs from its header");
  line_.clear();
  for (std::size_t i = 0; i < row.size(); ++i) {
    if (i > 0) line_ += ',';
    const TraceValue& v = row[i];
    if (const auto* d = std::get_if<double>(&v)) {
      append_double(line_, *d);
    } else if (const auto* n = std::get_if<std::int64_t>(&v)) {
      line_ += std::to_string(*n);
    } else if (const auto* s = std::get_if<std::string_view>(&v)) {
      check_label(path_, *s);
      line_ += *s;
    }
  }
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
}

void CsvTraceWriter::end() {
  if (file_ == nullptr) return;
  const bool failed = std::fflush(file_) != 0 || std::ferror(file_) != 0;
  std::fclose(file_);
  file_ = nullptr;
  if (failed) throw InputError({path_.string()}, "writing the trace failed (disk full?)");
}

}  // namespace telos
