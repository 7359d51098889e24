#pragma once
// A request to stop a long computation early, read by the loops that can run for a long time
// (Newton iterations and their line searches, arc-length correctors, Lanczos, the relaxation
// passes of a run). The library holds no flag of its own: the token only observes an atomic
// owned by its caller (the command line's signal handler sets it), so several runs in one
// process can be stopped independently, and a default token never stops.
//
// A stop is reported by throwing Interrupted from throw_if_stopped(). Callers check only at
// points where nothing half-updated is left behind (the top of an iteration, before a
// trial), so the exception unwinds to the last converged state.

#include <atomic>

#include "memshell/core/error.h"

namespace memshell {

/// Thrown when a StopToken reports a stop; reason() is the value the flag held (the command
/// line stores the signal number there).
class Interrupted : public Error {
 public:
  explicit Interrupted(int reason);
  int reason() const { return reason_; }

 private:
  int reason_ = 0;
};

/// Read-only view of a stop flag: stop requested while *flag != 0.
class StopToken {
 public:
  /// A token that never stops.
  StopToken() = default;
  /// @param[in] flag  set to a non-zero value (e.g. a signal number) to request a stop; must
  ///                  outlive every copy of the token
  explicit StopToken(const std::atomic<int>* flag) : flag_(flag) {}

  bool stop_requested() const noexcept { return reason() != 0; }
  /// The flag's value (0: no stop).
  int reason() const noexcept { return flag_ ? flag_->load(std::memory_order_relaxed) : 0; }
  /// @throws Interrupted when a stop is requested
  void throw_if_stopped() const {
    if (const int r = reason(); r != 0) throw Interrupted(r);
  }

 private:
  const std::atomic<int>* flag_ = nullptr;
};

}  // namespace memshell
