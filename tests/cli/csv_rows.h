#pragma once
// The rows of a CSV file that memshell or its tools wrote, each split at the commas outside
// double quotes (a quoted cell such as an eigenvalue list keeps its commas; the quotes are
// dropped). A trailing comma gives a last, empty cell. Test helper of tests/cli.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace memshell::test {

inline std::vector<std::vector<std::string>> csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (const char ch : line) {
      if (ch == '"') {
        quoted = !quoted;
      } else if (ch == ',' && !quoted) {
        cells.emplace_back();
      } else {
        cells.back() += ch;
      }
    }
    rows.push_back(std::move(cells));
  }
  return rows;
}

}  // namespace memshell::test
