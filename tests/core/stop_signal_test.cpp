#include "telos/core/stop_signal.hpp"

#include <gtest/gtest.h>

#include <csignal>

namespace telos::core {
namespace {

sighandler_t handler_of(int signal_number) {
  struct sigaction now {};
  sigaction(signal_number, nullptr, &now);
  return now.sa_handler;
}

// The batch policy: SIGINT and SIGTERM only set the flag (the process goes on); the exit code is
// 128 + the signal; a second signal would take the default action; a new StopSignal starts
// clear; the previous handler comes back after it.
TEST(StopSignal, BatchSignalsSetTheFlagAndASecondOneWouldEndTheProcess) {
  {
    const StopSignal stop(StopPolicy::kBatch);
    EXPECT_FALSE(StopSignal::requested());
    EXPECT_EQ(StopSignal::exit_code(), 0);
    EXPECT_NE(handler_of(SIGINT), SIG_DFL);
    ASSERT_EQ(std::raise(SIGINT), 0);
    EXPECT_TRUE(StopSignal::requested());
    EXPECT_EQ(StopSignal::received(), SIGINT);
    EXPECT_EQ(StopSignal::exit_code(), 130);
    EXPECT_EQ(handler_of(SIGINT), SIG_DFL) << "a second SIGINT ends the process";
    EXPECT_EQ(handler_of(SIGHUP), SIG_DFL) << "SIGHUP is not a batch stop signal";
  }
  {
    const StopSignal stop(StopPolicy::kBatch);
    EXPECT_FALSE(StopSignal::requested());
    ASSERT_EQ(std::raise(SIGTERM), 0);
    EXPECT_EQ(StopSignal::exit_code(), 143);
  }
  EXPECT_EQ(handler_of(SIGINT), SIG_DFL);
  EXPECT_EQ(handler_of(SIGTERM), SIG_DFL);
}

// The hardware policy: SIGINT, SIGTERM and SIGHUP are caught; the first names why the run
// ended and later ones are ignored, so nothing cuts the stop sequence short.
TEST(StopSignal, HardwareKeepsTheFirstSignalAndIgnoresLaterOnes) {
  {
    const StopSignal signals(StopPolicy::kHardware);
    EXPECT_EQ(StopSignal::received(), 0);
    ASSERT_EQ(std::raise(SIGINT), 0);
    ASSERT_EQ(std::raise(SIGHUP), 0);
    ASSERT_EQ(std::raise(SIGINT), 0);  // still caught: the process is alive to check it
    EXPECT_EQ(StopSignal::received(), SIGINT) << "the first signal names why the run ended";
    EXPECT_EQ(StopSignal::flag().load(), SIGINT);
    EXPECT_EQ(StopSignal::exit_code(), 130);
  }
  const StopSignal again(StopPolicy::kHardware);  // a fresh scope starts clear
  EXPECT_EQ(StopSignal::received(), 0);
  ASSERT_EQ(std::raise(SIGHUP), 0);
  EXPECT_EQ(StopSignal::exit_code(), 129);
}

TEST(StopSignal, ExitCodeIs128PlusTheSignal) {
  EXPECT_EQ(exit_code_for_signal(SIGINT), 130);
  EXPECT_EQ(exit_code_for_signal(SIGTERM), 143);
  EXPECT_EQ(exit_code_for_signal(SIGHUP), 129);
}

}  // namespace
}  // namespace telos::core
