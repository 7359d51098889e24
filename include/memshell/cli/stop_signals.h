#pragma once
// SIGINT and SIGTERM during `memshell run`: the first asks the run to stop (a StopToken over
// the handler's flag: the run drops the step being solved, writes its summary with status
// "interrupted" and returns; the command exits with 128 + the signal number, 130 after
// Ctrl-C, 143 after SIGTERM). A second signal exits at once (_exit, 128 + its number): every
// output file is written atomically, so the files of the last converged step stay complete
// (in the staging directory: output/run_directory.h).

#include <signal.h>

#include "memshell/core/stop_token.h"

namespace memshell::cli {

/// Installs the handlers for its lifetime (one instance at a time) and restores the
/// previous ones after.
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

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

}  // namespace memshell::cli
