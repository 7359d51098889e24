#include "memshell/cli/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace memshell::cli {

namespace {

std::string duration(double s) {
  if (!(s >= 0.0)) return "?";
  char buf[32];
  const long t = std::lround(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else if (t >= 60)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else
    std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

}  // namespace

std::string ProgressBar::text(const driver::RunProgress& p, int width) {
  const double done = p.steps == 0 ? 0.0
                                   : (static_cast<double>(p.step) - (p.step_done ? 0.0 : 1.0)) /
                                         static_cast<double>(p.steps);
  const int filled = std::clamp(static_cast<int>(std::floor(done * width)), 0, width);
  // Built by append: GCC 12 warns (-Wrestrict, a known false positive) on "[" + string&&.
  std::string bar;
  bar.reserve(static_cast<std::size_t>(width) + 2);
  bar.append(1, '[').append(static_cast<std::size_t>(filled), '#');
  bar.append(static_cast<std::size_t>(width - filled), '.').append(1, ']');
  char buf[200];
  std::snprintf(buf, sizeof buf, " step %zu/%zu  p = %.4g  newton %d  rel %.1e  %s  ETA %s",
                p.step, p.steps, p.parameter, p.newton_iteration, p.relative_residual,
                duration(p.elapsed_s).c_str(), duration(p.eta_s).c_str());
  return bar + buf;
}

void ProgressBar::update(const driver::RunProgress& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = text(p, width_);
  std::cerr << '\r' << last_ << "\033[K" << std::flush;
}

void ProgressBar::clear_locked() {
  if (!last_.empty()) std::cerr << "\r\033[K";
}

Log ProgressBar::log_sink(LogLevel min_level) {
  return Log(
      [this](LogLevel level, const std::string& m) {
        std::lock_guard<std::mutex> lock(mutex_);
        clear_locked();
        if (level == LogLevel::warning) std::cerr << "warning: ";
        std::cerr << m << '\n';
        if (!last_.empty()) std::cerr << last_ << "\033[K" << std::flush;
      },
      min_level);
}

ProgressBar::~ProgressBar() {
  std::lock_guard<std::mutex> lock(mutex_);
  clear_locked();
  std::cerr << std::flush;
}

}  // namespace memshell::cli
