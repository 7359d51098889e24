#include "memshell/cli/progress_lines.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace memshell::cli {

ProgressLines::ProgressLines(double interval_s)
    : interval_s_(interval_s), last_(std::chrono::steady_clock::now()) {}

std::string ProgressLines::text(const driver::RunProgress& p) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "progress: step %zu/%zu  p = %.6g  newton %d  rel %.2e  %.0f s",
                p.step, p.steps, p.parameter, p.newton_iteration, p.relative_residual,
                std::floor(p.elapsed_s));
  return buf;
}

void ProgressLines::update(const driver::RunProgress& p) {
  if (p.step_done) return;  // the log's step line says it
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  std::cerr << text(p) + '\n' << std::flush;
}

}  // namespace memshell::cli
