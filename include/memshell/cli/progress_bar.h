#pragma once
// The one-line progress bar of `memshell run` on a terminal: step,
// parameter, Newton iteration and relative residual, elapsed time and ETA, redrawn in place
// with a carriage return. Log lines printed through log_sink() first clear the bar and
// then redraw it, so messages and the bar never mix. Off a terminal the CLI does not use
// it (plain log lines only), and --quiet turns it off.

#include <mutex>
#include <string>

#include "memshell/core/log.h"
#include "memshell/driver/run_case.h"

namespace memshell::cli {

class ProgressBar {
 public:
  /// @param[in] width  characters of the bar itself (the text follows it)
  explicit ProgressBar(int width = 24) : width_(width) {}
  ~ProgressBar();
  /// Redraw with the latest progress (called from the solver thread).
  void update(const driver::RunProgress& p);
  /// A stderr log at min_level that clears the bar before each message.
  Log log_sink(LogLevel min_level);
  /// The bar text without control characters (for tests).
  static std::string text(const driver::RunProgress& p, int width);

 private:
  void clear_locked();
  std::mutex mutex_;
  std::string last_;
  int width_;
};

}  // namespace memshell::cli
