#pragma once
// SIGINT and SIGTERM of the command line.
//
// During `memshell run` the first asks the run to stop (a StopToken over the program's stop
// flag: the run drops the step being solved, writes its summary with status "interrupted" and
// returns; the command exits with 128 + the signal number, 130 after Ctrl-C, 143 after
// SIGTERM). A second signal, or a signal to any other command, exits at once (_exit, 128 + its
// number): every output file is written atomically, so the files of the last converged step
// stay complete (in the staging directory: output/run_directory.h).
//
// The signals are taken by a thread of their own (sigwait) and are blocked in every other
// thread, not caught by a handler. A handler would share the process's signal dispositions with
// the libraries: METIS (through CHOLMOD's and MUMPS's orderings) installs its own SIGTERM
// handler with signal() for each call and restores ours with signal()'s one-shot semantics, so a
// SIGTERM during an ordering was lost and the run went on. A blocked signal waits for the
// watching thread whatever the disposition.

#include "memshell/core/stop_token.h"

namespace memshell::cli {

/// The program's signal watch: blocks SIGINT and SIGTERM in the calling thread (which every
/// thread it starts afterwards inherits) and takes them on a thread of its own. Construct it
/// first in main(), before MPI, OpenMP or any library starts a thread; one per program.
class SignalWatch {
 public:
  SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;
};

/// While it lives, the first SIGINT or SIGTERM sets the stop flag that token() reads instead of
/// ending the program (one instance at a time, under a SignalWatch).
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// The token the run reads; its reason is the signal number.
  StopToken token() const;
  /// The exit code for a run stopped by this token's signal (128 + signal number).
  static int exit_code(int signal_number) { return 128 + signal_number; }
};

}  // namespace memshell::cli
