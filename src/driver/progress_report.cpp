// Progress of a run (progress_report.h).
#include "memshell/driver/progress_report.h"

namespace memshell::driver {

ProgressReport::ProgressReport(const RunSettings& settings, std::size_t total_steps,
                               std::size_t first, solver::NewtonSolver& newton)
    : settings_(settings), first_(first), t_run_(std::chrono::steady_clock::now()) {
  progress_.steps = total_steps;
  newton.set_observer([this](const solver::NewtonIteration& row) {
    progress_.newton_iteration = row.iteration;
    progress_.relative_residual = row.relative_residual;
    report(false);
  });
}

void ProgressReport::begin(std::size_t i, double parameter) {
  progress_.step = i + 1;
  progress_.parameter = parameter;
}

void ProgressReport::report(bool step_done) {
  if (!settings_.progress) return;
  progress_.step_done = step_done;
  progress_.elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_run_).count();
  const std::size_t done = progress_.step - first_ - (step_done ? 0 : 1);
  const std::size_t left = progress_.steps - progress_.step + (step_done ? 0 : 1);
  progress_.eta_s = done > 0 ? progress_.elapsed_s / static_cast<double>(done) *
                                   static_cast<double>(left)
                             : -1.0;
  settings_.progress(progress_);
}

}  // namespace memshell::driver
