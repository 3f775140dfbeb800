// A sweep killed with SIGKILL at several points and resumed each time ends with exactly the
// tables of an uninterrupted sweep: nothing committed is lost, nothing is stored twice.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "scenarios/sweep/test_files.hpp"
#include "telos/scenarios/results_database.hpp"

extern char** environ;

namespace telos::scenarios {
namespace {

using testing::scratch_dir;

pid_t spawn_toy_sweep(const std::filesystem::path& db, const std::string& delay_us) {
  std::vector<std::string> args{std::string(TELOS_SWEEP_TOY_TOOL),
                                "--db",
                                db.string(),
                                "--trials",
                                "25",
                                "--threads",
                                "2",
                                "--delay-us",
                                delay_us};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  EXPECT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

int wait_exit(pid_t pid) {
  int status = 0;
  EXPECT_EQ(waitpid(pid, &status, 0), pid);
  return status;
}

// The stored trial count, or 0 while the child has not yet recorded its sweep.
std::size_t stored_trials(const std::filesystem::path& db) {
  try {
    return ResultsDatabase::open_existing(db).trial_count();
  } catch (const InputError&) {
    return 0;
  }
}

TEST(ResumeAfterKill, KilledRunsResumeToTheUninterruptedTables) {
  const auto dir = scratch_dir();
  // 12 cells x 25 trials = 300 trials of 2 ms on 2 threads: about 0.3 s per full run.
  const auto reference_db = dir / "reference.db";
  ASSERT_EQ(WEXITSTATUS(wait_exit(spawn_toy_sweep(reference_db, "0"))), 0);
  const std::string reference = ResultsDatabase::open_existing(reference_db).dump();

  const auto db = dir / "killed.db";
  std::size_t last = 0;
  for (const std::size_t kill_after : {1u, 60u, 150u, 240u}) {
    const pid_t pid = spawn_toy_sweep(db, "2000");
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    std::size_t seen = 0;
    while ((seen = stored_trials(db)) < kill_after && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(300));
    }
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    const int status = wait_exit(pid);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        << "the sweep finished before it could be killed";
    const std::size_t after = stored_trials(db);
    EXPECT_GE(after, seen);  // every commit seen before the kill survives it
    EXPECT_LT(after, 300u);
    EXPECT_GE(after, last);
    last = after;
  }
  ASSERT_EQ(WEXITSTATUS(wait_exit(spawn_toy_sweep(db, "0"))), 0);
  const auto resumed = ResultsDatabase::open_existing(db);
  EXPECT_EQ(resumed.trial_count(), 300u);
  EXPECT_EQ(resumed.dump(), reference);
}

TEST(ResumeAfterKill, ADifferentSweepIsRefusedWithOneLine) {
  const auto db = scratch_dir() / "s.db";
  ASSERT_EQ(WEXITSTATUS(wait_exit(spawn_toy_sweep(db, "0"))), 0);
  std::vector<std::string> args{std::string(TELOS_SWEEP_TOY_TOOL), "--db", db.string(), "--trials",
                                "26"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  const int status = wait_exit(pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(ResultsDatabase::open_existing(db).trial_count(), 300u);
}

}  // namespace
}  // namespace telos::scenarios
