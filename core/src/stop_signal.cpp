#include "telos/core/stop_signal.hpp"

#include "telos/core/check.hpp"

namespace telos::core {
namespace {

std::atomic<int> g_received{0};
std::atomic<bool> g_end_on_second{false};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<int>::is_always_lock_free, "the handler's store must be lock-free");
static_assert(std::atomic<bool>::is_always_lock_free, "the handler's load must be lock-free");

extern "C" void on_stop_signal(int signal_number) {
  // Only the first signal is kept: it names why the run ended.
  int expected = 0;
  g_received.compare_exchange_strong(expected, signal_number, std::memory_order_relaxed);
  if (g_end_on_second.load(std::memory_order_relaxed)) {
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigemptyset(&dfl.sa_mask);
    sigaction(signal_number, &dfl, nullptr);
  }
}

}  // namespace

const std::atomic<int>& StopSignal::flag() { return g_received; }

StopSignal::StopSignal(StopPolicy policy) : previous_{} {
  TELOS_CHECK(!g_installed.exchange(true), "only one StopSignal may be alive");
  g_received.store(0);
  const bool batch = policy == StopPolicy::kBatch;
  g_end_on_second.store(batch);
  signals_[count_++] = SIGINT;
  signals_[count_++] = SIGTERM;
  if (!batch) signals_[count_++] = SIGHUP;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  // A batch's blocking calls (SQLite's, a pipe read) resume; a hardware loop's return early.
  action.sa_flags = batch ? SA_RESTART : 0;
  for (int i = 0; i < count_; ++i) {
    TELOS_CHECK(sigaction(signals_[i], &action, &previous_[i]) == 0,
                "cannot install a stop-signal handler");
  }
}

StopSignal::~StopSignal() {
  for (int i = 0; i < count_; ++i) sigaction(signals_[i], &previous_[i], nullptr);
  g_installed.store(false);
}

}  // namespace telos::core
