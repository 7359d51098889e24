#pragma once
// Helpers shared by the scene tests that call run_case: a fresh output directory, a run of
// one of the repository's case files, and a measure of a step record by name.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "memshell/core/log.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"

namespace memshell::scene::test {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;

/// An empty directory <tmp>/memshell_<prefix>_<name> (removed first if it exists).
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("memshell_" + prefix + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// Runs cases/<case_file> of the source tree with the overrides, one thread, into
/// fresh_dir(prefix, name).
inline RunResult run_source_case(const std::string& case_file,
                                 const std::vector<std::string>& overrides,
                                 const std::string& prefix, const std::string& name) {
  const LoadedCase lc = load_case(
      (std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / case_file).string(), overrides);
  RunSettings settings;
  settings.out_dir = fresh_dir(prefix, name);
  settings.threads = 1;
  return run_case(lc, settings, Log());
}

/// The measure `name` of a step (a test failure and 0 if it is missing).
inline double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

}  // namespace memshell::scene::test
