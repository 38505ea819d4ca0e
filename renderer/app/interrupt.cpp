#include "app/interrupt.h"

#include <signal.h>

#include <atomic>

namespace pathcast::app {

namespace {

std::atomic<int> g_requested{0};
struct sigaction g_old_int, g_old_term;

extern "C" void on_stop_signal(int sig) {
  int expected = 0;
  if (g_requested.compare_exchange_strong(expected, sig)) return;
  // Asked twice: stop now, the way the default action would.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

}  // namespace

static_assert(std::atomic<int>::is_always_lock_free, "a signal handler may only touch lock-free atomics");

StopOnSignals::StopOnSignals() {
  g_requested.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // writes and waits in flight carry on
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
}

StopOnSignals::~StopOnSignals() {
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
}

int StopOnSignals::requested() { return g_requested.load(); }

int StopOnSignals::exit_status(int signal) { return 128 + signal; }

}  // namespace pathcast::app
