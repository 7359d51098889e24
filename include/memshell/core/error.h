#pragma once
// Errors that stay on in Release builds. The library throws; only the
// command line (src/cli) maps them to exit codes: InputError and MeshError -> 2,
// ConvergenceError -> 3, anything else -> 1. The library never calls exit().

#include <sstream>
#include <stdexcept>
#include <string>

namespace memshell {

/// Base of every memshell exception; what() is the full message for the user.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Invalid user input: command line, case file, option value. Carries where it was found.
class InputError : public Error {
 public:
  /// @param[in] file  the file the input came from ("" for the command line)
  /// @param[in] key   dotted case-file key or option name ("" if none)
  /// @param[in] line  1-based line in file, or 0 when unknown
  InputError(std::string message, std::string file = {}, std::string key = {}, int line = 0);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }

 private:
  std::string file_;
  std::string key_;
  int line_ = 0;
};

/// A mesh that cannot be used: names the file and the offending element.
class MeshError : public Error {
 public:
  /// @param[in] element  e.g. "face 12", "edge (3, 7)", "vertex 5" ("" if none)
  MeshError(std::string message, std::string file = {}, std::string element = {});
  const std::string& file() const { return file_; }
  const std::string& element() const { return element_; }

 private:
  std::string file_;
  std::string element_;
};

/// A solver that did not converge; the caller still holds the last converged state.
class ConvergenceError : public Error {
 public:
  /// @param[in] step      index of the load step that failed
  /// @param[in] residual  last relative residual reached
  ConvergenceError(std::string message, int step = -1, double residual = -1.0);
  int step() const { return step_; }
  double residual() const { return residual_; }

 private:
  int step_ = -1;
  double residual_ = -1.0;
};

namespace detail {
[[noreturn]] void assert_fail(const char* expr, const char* file, int line, const std::string& msg);
}  // namespace detail

}  // namespace memshell

/// Debug-only check for programming errors; compiled out with NDEBUG.
#ifndef NDEBUG
#define MEMSHELL_ASSERT(cond, msg)                                                   \
  do {                                                                               \
    if (!(cond)) {                                                                   \
      std::ostringstream memshell_assert_os_;                                        \
      memshell_assert_os_ << msg;                                                    \
      ::memshell::detail::assert_fail(#cond, __FILE__, __LINE__, memshell_assert_os_.str()); \
    }                                                                                \
  } while (false)
#else
#define MEMSHELL_ASSERT(cond, msg) \
  do {                             \
  } while (false)
#endif
