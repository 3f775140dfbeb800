#include "telos/core/input_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "telos/core/input_error.hpp"

namespace telos {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string error_of(const fs::path& path, std::size_t max_bytes) {
  try {
    (void)read_input_file(path, max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("telos_input_file_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(ReadInputFile, DropsAUtf8ByteOrderMarkOnly) {
  const fs::path p = scratch("bom.csv");
  std::ofstream(p, std::ios::binary) << "\xEF\xBB\xBFt,x\n0,1\n";
  EXPECT_EQ(read_input_file(p, 1024), "t,x\n0,1\n");
  std::ofstream(p, std::ios::binary) << "t,\xEF\xBB\xBFx\n";  // not leading: kept
  EXPECT_EQ(read_input_file(p, 1024), "t,\xEF\xBB\xBFx\n");
  fs::remove(p);
}

TEST(ReadInputFile, RefusesMoreThanTheBoundAndStopsReadingThere) {
  const fs::path p = scratch("big.yaml");
  std::ofstream(p, std::ios::binary) << std::string(101, 'a');
  EXPECT_EQ(read_input_file(p, 101).size(), 101u);
  EXPECT_THAT(error_of(p, 100),
              HasSubstr("big.yaml: the file is larger than 100 bytes, the most telos reads"));
  fs::remove(p);
  // An endless input is refused once the bound is passed (it would otherwise never end).
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(error_of("/dev/zero", std::size_t{1} << 20),
            "/dev/zero: the file is larger than 1 MiB, the most telos reads from an input of "
            "this kind");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
}

TEST(ReadInputFile, NamesADirectoryAndAMissingFile) {
  EXPECT_EQ(error_of(fs::temp_directory_path(), 1024),
            fs::temp_directory_path().string() + ": is a directory; expected a file");
  EXPECT_EQ(error_of("/nonexistent/telos.yaml", 1024),
            "/nonexistent/telos.yaml: cannot open the file: No such file or directory");
}

TEST(ReadInputFile, ReadsAPipeInOnePass) {
  const fs::path fifo = scratch("pipe");
  fs::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << "name: piped\n"; });
  EXPECT_EQ(read_input_file(fifo, 1024), "name: piped\n");
  writer.join();
  fs::remove(fifo);
}

}  // namespace
}  // namespace telos
