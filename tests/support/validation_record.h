// One verified number of a validation test, for docs/validation.md (tools/validation-report).
//
// A validation test calls record_validation (a global function: the same call from any
// namespace) next to the EXPECT/ASSERT that checks the number:
//   record_validation("sphere bending energy / 4 pi kB", 1.0, "exact", e, "icosphere level 2");
// It appends one JSON line (the quantity, the reference and its source, memshell's value, the
// error, the mesh, the test's name and its run time so far) to the file named by
// MEMSHELL_VALIDATION_RECORD, which tests/CMakeLists.txt sets for every GoogleTest program;
// without it the call does nothing. The error is relative to the reference, or absolute when
// the reference is 0. ctest runs each test in a process of its own, so the time since the
// process started is the test's run time.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <unistd.h>

namespace validation_record_detail {
// The test program's start: a function-local static initialised before main runs any test.
inline std::chrono::steady_clock::time_point process_start() {
  static const auto start = std::chrono::steady_clock::now();
  return start;
}
inline const auto process_start_at_load = process_start();

// Names this process's records, so that the report keeps only a test's latest run.
inline std::string run_id() {
  static const std::string id =
      std::to_string(::getpid()) + "-" +
      std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
  return id;
}

inline std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') { out += "\\n"; continue; }
    out += c;
  }
  return out + "\"";
}

inline std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}
}  // namespace validation_record_detail

inline void record_validation(std::string_view quantity, double reference, std::string_view source,
                              double value, std::string_view mesh) {
  const char* path = std::getenv("MEMSHELL_VALIDATION_RECORD");
  if (path == nullptr || *path == '\0') return;
  const double error = reference != 0.0 ? (value - reference) / std::abs(reference)
                                        : value - reference;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                       validation_record_detail::process_start()).count();
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "";
  const std::string line =
      "{\"test\": " + validation_record_detail::json_string(test) + ", \"run\": " +
      validation_record_detail::json_string(validation_record_detail::run_id()) + ", \"quantity\": " +
      validation_record_detail::json_string(quantity) + ", \"reference\": " + validation_record_detail::json_number(reference) +
      ", \"source\": " + validation_record_detail::json_string(source) + ", \"value\": " +
      validation_record_detail::json_number(value) + ", \"error\": " + validation_record_detail::json_number(error) +
      ", \"relative\": " + (reference != 0.0 ? "true" : "false") + ", \"mesh\": " +
      validation_record_detail::json_string(mesh) + ", \"time_s\": " + validation_record_detail::json_number(seconds) + "}\n";
  // One write of the whole line in append mode: lines of tests running at once do not mix.
  if (std::FILE* f = std::fopen(path, "a")) {
    std::fwrite(line.data(), 1, line.size(), f);
    std::fclose(f);
  }
}

