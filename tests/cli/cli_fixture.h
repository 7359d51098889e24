#pragma once
// Helpers for tests that run the executable (MEMSHELL_EXE): fresh directories, whole files,
// and a GoogleTest fixture with a directory per test and one run() that captures the exit
// code, stdout and stderr.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>

namespace memshell::test {

/// An empty directory <tmp>/memshell_<prefix>_<name> (removed first if it exists).
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("memshell_" + prefix + "_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The whole file (empty if it cannot be read).
inline std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliResult {
  int code = -1;
  std::string out, err;
};

class CliTest : public ::testing::Test {
 protected:
  /// @param[in] prefix  the directory's name before a random suffix
  /// @param[in] in_dir  run() starts memshell in the test's directory (relative paths)
  CliTest(std::string prefix, bool in_dir) : prefix_(std::move(prefix)), in_dir_(in_dir) {}

  void SetUp() override {
    std::random_device rd;
    dir_ = std::filesystem::temp_directory_path() /
           (prefix_ + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
    return file(name);
  }
  static std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static std::string q(const std::string& s) { return "'" + s + "'"; }
  /// Runs memshell with `args` (already quoted where needed).
  CliResult run(const std::string& args) const {
    const std::string out = file("stdout.txt"), err = file("stderr.txt");
    const std::string cmd = (in_dir_ ? "cd " + q(dir_.string()) + " && " : std::string()) +
                            q(MEMSHELL_EXE) + " " + args + " >" + q(out) + " 2>" + q(err);
    const int status = std::system(cmd.c_str());
    CliResult r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }

  std::filesystem::path dir_;

 private:
  std::string prefix_;
  bool in_dir_;
};

}  // namespace memshell::test
