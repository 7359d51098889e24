// `memshell run` with settings it cannot honour (integer keys beyond what their setting
// holds, point data that no run writes): exit code 2, the key on stderr, no run directory.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string output;
};

Result run(const std::string& name, const std::string& case_text, const std::string& extra) {
  const fs::path dir = fs::temp_directory_path() / ("memshell_integer_keys_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << case_text;
  const fs::path log = dir / "log.txt";
  const std::string cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" +
                          (dir / "case.toml").string() + "\" --out \"" + (dir / "out").string() +
                          "\" --quiet " + extra + " > \"" + log.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::ostringstream ss;
  ss << in.rdbuf();
  r.output = ss.str();
  EXPECT_FALSE(fs::exists(dir / "out")) << "output written for a refused case";
  return r;
}

const char* kDisk =
    "[mesh]\ngenerator = \"disk\"\nradius = 50.0\nedge_length = 10.0\n"
    "[material]\nkB = 40.0\n"
    "[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
    "[[load]]\ntype = \"point_force\"\npoint = [0.0, 0.0, 0.0]\nvalue = 1.0\n"
    "[continuation]\nsteps = 2\n";

void expect_names(const Result& r, const std::string& a, const std::string& b) {
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(a), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(b), std::string::npos) << r.output;
}

TEST(IntegerKeysCli, StepsBeyondInt) {
  expect_names(run("steps", kDisk, "--set continuation.steps=2147483648"), "continuation.steps",
               "[1, 1000000]");
}

TEST(IntegerKeysCli, LargestTomlIntegerInTheFile) {
  std::string text = kDisk;
  text.replace(text.find("steps = 2"), 9, "steps = 9223372036854775807");
  expect_names(run("steps_file", text, ""), "continuation.steps", "[1, 1000000]");
}

TEST(IntegerKeysCli, MaxIterationsBeyondInt) {
  expect_names(run("max_iterations", kDisk, "--set solver.max_iterations=4294967296"),
               "solver.max_iterations", "[1, 2147483647]");
}

TEST(IntegerKeysCli, TorusSegmentsBeyondInt) {
  const char* torus =
      "[mesh]\ngenerator = \"torus\"\nR = 20.0\nr = 5.0\nn_major = 4294967299\nn_minor = 12\n"
      "[material]\nkB = 40.0\n";
  expect_names(run("n_major", torus, ""), "mesh.n_major", "[3, 2147483647]");
}

TEST(IntegerKeysCli, ArrayIndexBeyondSizeT) {
  expect_names(run("index", kDisk, "--set load.99999999999999999999.value=1"),
               "load.99999999999999999999.value", "out of range");
}

TEST(IntegerKeysCli, FieldsThatAreNeverWrittenAreRefused) {
  // Not an integer key, but the same contract: a setting the run cannot honour is exit 2.
  expect_names(run("fields", kDisk, "--set 'output.fields=[\"tension\"]'"), "output.fields",
               "tension");
}

}  // namespace
