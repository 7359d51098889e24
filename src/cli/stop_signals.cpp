// The signal watch of the command line (stop_signals.h).
#include "memshell/cli/stop_signals.h"

#include <pthread.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

namespace memshell::cli {

namespace {

// The program's one global, shared by the watching thread and the run's tokens. Lock-free.
// kNotArmed: no run listens, a signal ends the program; 0: a run listens, no stop yet; > 0:
// the first signal's number (the stop requested).
constexpr int kNotArmed = -1;
std::atomic<int> g_stop_signal{kNotArmed};
static_assert(std::atomic<int>::is_always_lock_free);

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

/// One signal taken: the first of a listening run is its stop, any other ends the program.
void take(int sig) {
  int listening = 0;
  if (!g_stop_signal.compare_exchange_strong(listening, sig)) ::_exit(StopSignals::exit_code(sig));
}

}  // namespace

SignalWatch::SignalWatch() {
  const sigset_t set = stop_set();
  ::pthread_sigmask(SIG_BLOCK, &set, nullptr);
  // sigtimedwait rather than sigwait: the thread looks at done_ ten times a second, so the
  // destructor can join it without sending a signal of its own.
  thread_ = std::thread([this, set] {
    const timespec tick{0, 100'000'000};
    while (!done_.load()) {
      siginfo_t info;
      const int sig = ::sigtimedwait(&set, &info, &tick);
      if (sig > 0) take(sig);
    }
  });
}

SignalWatch::~SignalWatch() {
  done_.store(true);
  thread_.join();
}

StopSignals::StopSignals() { g_stop_signal.store(0); }

StopSignals::~StopSignals() { g_stop_signal.store(kNotArmed); }

StopToken StopSignals::token() const { return StopToken(&g_stop_signal); }

}  // namespace memshell::cli
