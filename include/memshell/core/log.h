#pragma once
// A log sink passed down explicitly. Library code
// reports progress and warnings through a Log&; the CLI decides where it goes.

#include <functional>
#include <string>

namespace memshell {

enum class LogLevel { debug, info, warning };

class Log {
 public:
  using Sink = std::function<void(LogLevel, const std::string&)>;
  /// A log that discards everything (the default for library calls and tests).
  Log() = default;
  explicit Log(Sink sink, LogLevel min_level = LogLevel::info)
      : sink_(std::move(sink)), min_level_(min_level) {}
  void debug(const std::string& m) const { emit(LogLevel::debug, m); }
  void info(const std::string& m) const { emit(LogLevel::info, m); }
  void warning(const std::string& m) const { emit(LogLevel::warning, m); }
  bool enabled(LogLevel level) const { return sink_ && level >= min_level_; }

 private:
  void emit(LogLevel level, const std::string& m) const {
    if (enabled(level)) sink_(level, m);
  }
  Sink sink_;
  LogLevel min_level_ = LogLevel::info;
};

/// A log writing "warning: ..." / plain lines to stderr.
Log stderr_log(LogLevel min_level = LogLevel::info);

}  // namespace memshell
