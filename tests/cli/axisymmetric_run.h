#pragma once
// Helpers for the tests of `memshell run CASE --axisymmetric` through the executable
// (MEMSHELL_EXE): a case file of the source tree, one run, and a column of its history.csv.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_fixture.h"
#include "csv_rows.h"

namespace memshell::test {

inline std::filesystem::path source_case(const std::string& name) {
  return std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / name;
}

/// `memshell run case --axisymmetric --out out --quiet extra`; the exit code, output in log.
inline int run_axisymmetric(const std::filesystem::path& case_file,
                            const std::filesystem::path& out, const std::string& extra,
                            std::string& log) {
  const std::filesystem::path log_file = out.parent_path() / (out.filename().string() + ".log");
  const std::string cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" + case_file.string() +
                          "\" --axisymmetric --out \"" + out.string() + "\" --quiet " + extra +
                          " > \"" + log_file.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  log = read(log_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The column of history.csv named `name`, as numbers.
inline std::vector<double> column(const std::filesystem::path& csv, const std::string& name) {
  const auto rows = csv_rows(csv);
  std::vector<double> out;
  if (rows.empty()) return out;
  std::size_t c = 0;
  while (c < rows[0].size() && rows[0][c] != name) ++c;
  if (c == rows[0].size()) return out;
  for (std::size_t i = 1; i < rows.size(); ++i) out.push_back(std::stod(rows[i][c]));
  return out;
}

}  // namespace memshell::test
