#include "telos/scenarios/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace telos::scenarios {
namespace {

// While installed, SIGINT and SIGTERM only set the flag (the process goes on); the exit code is
// 128 + the signal; a new StopSignal starts clear; the previous handler comes back after it.
TEST(StopSignal, SignalsSetTheFlagAndTheExitCode) {
  {
    const StopSignal stop;
    EXPECT_FALSE(StopSignal::requested());
    EXPECT_EQ(StopSignal::exit_code(), 0);
    ASSERT_EQ(std::raise(SIGINT), 0);
    EXPECT_TRUE(StopSignal::requested());
    EXPECT_EQ(StopSignal::signal_number(), SIGINT);
    EXPECT_EQ(StopSignal::exit_code(), 130);
  }
  {
    const StopSignal stop;
    EXPECT_FALSE(StopSignal::requested());
    ASSERT_EQ(std::raise(SIGTERM), 0);
    EXPECT_EQ(StopSignal::exit_code(), 143);
  }
  struct sigaction now {};
  sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_DFL);
}

}  // namespace
}  // namespace telos::scenarios
