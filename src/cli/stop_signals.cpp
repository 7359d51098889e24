// The signal handler of `memshell run` (stop_signals.h).
#include "memshell/cli/stop_signals.h"

#include <unistd.h>

#include <atomic>

namespace memshell::cli {

namespace {

// The program's one global: a signal handler can reach nothing else. Lock-free, so setting
// it is async-signal-safe; 0 = no stop, else the first signal's number.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  int none = 0;
  // The second signal: leave now (_exit is async-signal-safe; nothing is flushed, and every
  // file the run has written is complete: temp + rename).
  if (!g_stop_signal.compare_exchange_strong(none, sig)) ::_exit(StopSignals::exit_code(sig));
}

}  // namespace

StopSignals::StopSignals() {
  g_stop_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // reads and writes in progress carry on; the run polls the flag
  ::sigaction(SIGINT, &sa, &old_int_);
  ::sigaction(SIGTERM, &sa, &old_term_);
}

StopSignals::~StopSignals() {
  ::sigaction(SIGINT, &old_int_, nullptr);
  ::sigaction(SIGTERM, &old_term_, nullptr);
}

StopToken StopSignals::token() const { return StopToken(&g_stop_signal); }

}  // namespace memshell::cli
