#pragma once
// Progress of a run for RunSettings::progress (e.g. the command line's bar): sent after
// every Newton iteration and every converged step; the ETA extrapolates the mean time of the
// steps solved so far in this run.

#include <chrono>
#include <cstddef>

#include "memshell/driver/run_case.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

class ProgressReport {
 public:
  /// Observes newton's iterations (newton and settings outlive this object, which is not
  /// moved). first: the first step solved in this run (a resumed run's earlier ones are
  /// not in the ETA).
  ProgressReport(const RunSettings& settings, std::size_t total_steps, std::size_t first,
                 solver::NewtonSolver& newton);
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;
  /// Step i (0-based) is being solved at `parameter`.
  void begin(std::size_t i, double parameter);
  /// It converged.
  void done() { report(true); }

 private:
  void report(bool step_done);

  const RunSettings& settings_;
  std::size_t first_;
  std::chrono::steady_clock::time_point t_run_;
  RunProgress progress_;
};

}  // namespace memshell::driver
