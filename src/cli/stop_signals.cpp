// The signal watch of the command line (stop_signals.h).
#include "memshell/cli/stop_signals.h"

#include <dlfcn.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <thread>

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
  // OpenBLAS (its pthread build) starts its thread pool when the library loads, before main,
  // with the signals unblocked: such a thread would take them, and inside a METIS call
  // GKlib's handler would longjmp on it (a crash). OpenBLAS's own fork preparation ends the
  // pool, which it starts again, from the calling thread and so with its mask, at the next
  // threaded BLAS call; other BLAS libraries have no such symbol and nothing is done.
  using Shutdown = int (*)();
  if (const auto shutdown = reinterpret_cast<Shutdown>(::dlsym(RTLD_DEFAULT, "blas_thread_shutdown_")))
    shutdown();
  // Detached: it waits for the program's lifetime and ends with the process, so that no
  // command waits for it on the way out.
  std::thread([set] {
    for (;;) {
      int sig = 0;
      if (::sigwait(&set, &sig) == 0) take(sig);
    }
  }).detach();
}

StopSignals::StopSignals() { g_stop_signal.store(0); }

StopSignals::~StopSignals() { g_stop_signal.store(kNotArmed); }

StopToken StopSignals::token() const { return StopToken(&g_stop_signal); }

}  // namespace memshell::cli
