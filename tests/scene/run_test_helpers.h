#pragma once
// Helpers shared by the scene tests that call run_case: a fresh output directory and a
// measure of a step record by name.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "memshell/output/run_writer.h"

namespace memshell::scene::test {

/// An empty directory <tmp>/memshell_<prefix>_<name> (removed first if it exists).
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("memshell_" + prefix + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The measure `name` of a step (a test failure and 0 if it is missing).
inline double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

}  // namespace memshell::scene::test
