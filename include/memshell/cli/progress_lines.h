#pragma once
// Progress of `memshell run` off a terminal (pipes, nohup, log files): the per-step lines
// come from the log; inside a long step this prints a plain line, at most one per interval,
// with the step, parameter, Newton iteration, relative residual and elapsed time, so a log
// shows that the run is alive. No carriage returns or escape sequences. --quiet and
// --verbose turn it off (--verbose prints every Newton iteration anyway).

#include <chrono>
#include <string>

#include "memshell/driver/run_case.h"

namespace memshell::cli {

class ProgressLines {
 public:
  /// @param[in] interval_s  seconds between two lines (0: a line at every Newton iteration)
  explicit ProgressLines(double interval_s);
  /// Called with every progress report (from the solver thread): prints a line to stderr
  /// when the interval has passed since the last line (or the start) and the step is not done.
  void update(const driver::RunProgress& p);
  /// The line for a report, without the newline (for tests).
  static std::string text(const driver::RunProgress& p);

 private:
  double interval_s_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace memshell::cli
