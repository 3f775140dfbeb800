#include "telos/core/output_set.hpp"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "telos/core/input_error.hpp"

namespace telos {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("telos_output_set_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename());
    std::sort(out.begin(), out.end());
    return out;
  }
  static std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(OutputSetTest, NothingAppearsBeforeCommitAndEverythingAfter) {
  std::ofstream(dir_ / "old.csv") << "old contents";
  OutputSet set;
  set.write(dir_ / "old.csv", "new");
  set.write(dir_ / "fresh.json", "{}");
  EXPECT_EQ(slurp(dir_ / "old.csv"), "old contents");
  EXPECT_FALSE(fs::exists(dir_ / "fresh.json"));
  set.commit();
  EXPECT_EQ(slurp(dir_ / "old.csv"), "new");
  EXPECT_EQ(slurp(dir_ / "fresh.json"), "{}");
  EXPECT_EQ(names(), (std::vector<std::string>{"fresh.json", "old.csv"}));  // no temporaries
}

TEST_F(OutputSetTest, AFailedSetLeavesNothingItStarted) {
  {
    OutputSet set;
    set.create_directories(dir_ / "out" / "task");
    const fs::path trace = set.stage(dir_ / "out" / "task" / "trace.csv");
    std::ofstream(trace) << "half a trace";
    set.write(dir_ / "out" / "task" / "summary.json", "{}");
    EXPECT_THAT(error_of([&] { set.write(dir_ / "missing" / "x.json", "{}"); }),
                HasSubstr("missing/x.json: cannot create the output file"));
  }  // destroyed without commit: as if the command never ran
  EXPECT_TRUE(names().empty()) << names().front();
}

TEST_F(OutputSetTest, RefusesADirectoryAndATargetGivenTwice) {
  OutputSet set;
  EXPECT_EQ(error_of([&] { set.write(dir_, "x"); }),
            dir_.string() + ": is a directory; expected a file path");
  set.write(dir_ / "a.csv", "1");
  EXPECT_EQ(error_of([&] { set.write(dir_ / "a.csv", "2"); }),
            (dir_ / "a.csv").string() + ": given as two outputs of one command");
}

TEST_F(OutputSetTest, WritesThroughAFifoWithoutReplacingIt) {
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader that is already there, so the writer's open does not wait.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  ASSERT_GE(reader, 0);
  write_file_atomically(fifo, "through the pipe\n");
  char buf[64] = {};
  const ssize_t n = ::read(reader, buf, sizeof buf);
  ::close(reader);
  EXPECT_EQ(std::string(buf, static_cast<std::size_t>(std::max<ssize_t>(n, 0))),
            "through the pipe\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(names(), (std::vector<std::string>{"pipe"}));
}

TEST_F(OutputSetTest, WritesThroughACharacterDevice) {
  write_file_atomically("/dev/null", "discarded");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(OutputSetTest, WritesToAnOpenDescriptorAtItsPosition) {
  // /dev/fd/N is this process's descriptor N: written at its offset, not reopened and truncated.
  const fs::path file = dir_ / "log.txt";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, "before,", 7), 7);
  write_file_atomically("/dev/fd/" + std::to_string(fd), "after");
  ::close(fd);
  EXPECT_EQ(slurp(file), "before,after");
}

TEST_F(OutputSetTest, ALinkStaysALinkAndItsFileIsReplaced) {
  std::ofstream(dir_ / "real.csv") << "old";
  fs::create_symlink(dir_ / "real.csv", dir_ / "link.csv");
  write_file_atomically(dir_ / "link.csv", "new");
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.csv"));
  EXPECT_EQ(slurp(dir_ / "real.csv"), "new");
}

TEST_F(OutputSetTest, AnExistingFolderIsKeptWhenTheSetFails) {
  fs::create_directories(dir_ / "out");
  std::ofstream(dir_ / "out" / "notes.txt") << "mine";
  {
    OutputSet set;
    set.create_directories(dir_ / "out");
    set.write(dir_ / "out" / "summary.json", "{}");
  }
  EXPECT_EQ(slurp(dir_ / "out" / "notes.txt"), "mine");
  EXPECT_FALSE(fs::exists(dir_ / "out" / "summary.json"));
}

}  // namespace
}  // namespace telos
