#include "telos/core/csv_trace_writer.hpp"

#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <limits>
#include <sstream>

#include "telos/core/input_error.hpp"
#include "telos/core/memory_trace_sink.hpp"

namespace telos {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CsvTraceWriter, WritesHeaderAndRows) {
  const auto path = std::filesystem::temp_directory_path() / "telos_csv_writer_test.csv";
  {
    CsvTraceWriter w(path);
    const std::array<TraceColumn, 4> cols{
        {{"t", "s", ""}, {"n", "", ""}, {"mode", "", ""}, {"empty", "", ""}}};
    w.begin(cols);
    const std::array<TraceValue, 4> row{0.25, std::int64_t{3}, std::string_view("wrist"),
                                        std::monostate{}};
    w.write_row(row);
    w.end();
  }
  EXPECT_EQ(slurp(path), "t,n,mode,empty\n0.25,3,wrist,\n");
  std::filesystem::remove(path);
}

TEST(CsvTraceWriter, RejectsLabelsThatWouldBreakTheCsv) {
  const auto path = std::filesystem::temp_directory_path() / "telos_csv_writer_bad.csv";
  CsvTraceWriter w(path);
  const std::array<TraceColumn, 1> cols{{{"a,b", "", ""}}};
  EXPECT_THROW(w.begin(cols), InputError);
  std::filesystem::remove(path);
}

TEST(CsvTraceWriter, UnwritablePathIsAnInputError) {
  EXPECT_THROW(CsvTraceWriter("/nonexistent-dir/trace.csv"), InputError);
}

TEST(MemoryTraceSink, RendersCellsLikeTheCsvWriter) {
  MemoryTraceSink sink;
  const std::array<TraceColumn, 2> cols{{{"t", "s", ""}, {"g", "", ""}}};
  sink.begin(cols);
  const std::array<TraceValue, 2> row{1.5, std::string_view("cup")};
  sink.write_row(row);
  ASSERT_EQ(sink.rows().size(), 1u);
  EXPECT_EQ(sink.rows()[0][0], "1.5");
  EXPECT_EQ(sink.rows()[0][1], "cup");
  EXPECT_EQ(sink.column("g"), 1u);
}

}  // namespace
}  // namespace telos
