#include "telos/hardware/stop_signals.hpp"

#include <array>

#include "telos/core/check.hpp"

namespace telos::hardware {
namespace {

constexpr std::array<int, 3> kStopSignals = {SIGINT, SIGTERM, SIGHUP};

std::atomic<int> g_received{0};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<int>::is_always_lock_free, "the handler's store must be lock-free");

extern "C" void on_hil_stop_signal(int signal_number) {
  // Only the first signal is kept: it names why the run ended.
  int expected = 0;
  g_received.compare_exchange_strong(expected, signal_number, std::memory_order_relaxed);
}

}  // namespace

const std::atomic<int>& StopSignals::flag() { return g_received; }

StopSignals::StopSignals() : previous_{} {
  TELOS_CHECK(!g_installed.exchange(true), "only one StopSignals may be alive");
  g_received.store(0);
  struct sigaction action {};
  action.sa_handler = on_hil_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
    TELOS_CHECK(sigaction(kStopSignals[i], &action, &previous_[i]) == 0,
                "cannot install a stop-signal handler");
  }
}

StopSignals::~StopSignals() {
  for (std::size_t i = 0; i < kStopSignals.size(); ++i) {
    sigaction(kStopSignals[i], &previous_[i], nullptr);
  }
  g_installed.store(false);
}

}  // namespace telos::hardware
