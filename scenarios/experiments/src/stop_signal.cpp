#include "telos/scenarios/stop_signal.hpp"

#include <csignal>

#include "telos/core/check.hpp"

namespace telos::scenarios {

namespace {

// Written by the handler, read by the runners: a lock-free atomic is async-signal-safe.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

struct sigaction g_previous_int {};
struct sigaction g_previous_term {};
bool g_installed = false;

extern "C" void on_batch_stop_signal(int sig) {
  g_signal.store(sig);
  // A second signal ends the process the ordinary way.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  sigaction(sig, &dfl, nullptr);
}

}  // namespace

StopSignal::StopSignal() {
  TELOS_CHECK(!g_installed, "one StopSignal at a time");
  g_installed = true;
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = on_batch_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // blocking calls (SQLite's, a pipe read) resume
  sigaction(SIGINT, &action, &g_previous_int);
  sigaction(SIGTERM, &action, &g_previous_term);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &g_previous_int, nullptr);
  sigaction(SIGTERM, &g_previous_term, nullptr);
  g_installed = false;
}

bool StopSignal::requested() { return g_signal.load() != 0; }

int StopSignal::signal_number() { return g_signal.load(); }

int StopSignal::exit_code() {
  const int sig = g_signal.load();
  return sig == 0 ? 0 : 128 + sig;
}

}  // namespace telos::scenarios
