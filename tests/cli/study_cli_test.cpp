// End-to-end test of `memshell study convergence`: a relaxed sphere (area fixed, small
// pressure, so the sphere is the minimiser) at refinement levels 0 and 1; the bending energy
// approaches 4 pi kB (kB = 2 kappa) and the table says so.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/csv_rows.h"

namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd = std::string(MEMSHELL_EXE) + " " + args + " >/dev/null 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}


TEST(StudyConvergence, SphereEnergyErrorShrinksWithRefinement) {
  const fs::path dir = fs::temp_directory_path() / "memshell_study_cli_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream f(dir / "sphere.toml");
    f << "[case]\nname = \"study_sphere\"\n"
         "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 1\n"
         "[material]\nkB = 20.0\n"
         "[constraints]\narea = \"global\"\npressure = 0.02\n";
  }
  const double exact = 4.0 * M_PI * 20.0;
  ASSERT_EQ(run("study convergence " + (dir / "sphere.toml").string() +
                " --levels 0:1 --reference " + std::to_string(exact) + " --out " +
                (dir / "out").string()),
            0);
  const auto rows = memshell::test::csv_rows(dir / "out" / "convergence.csv");
  ASSERT_EQ(rows.size(), 3u);
  ASSERT_EQ(rows[0][0], "level");
  const double e0 = std::stod(rows[1][3]);
  const double e1 = std::stod(rows[2][3]);
  EXPECT_LT(e1, 0.5 * e0) << "one subdivision level must at least halve the energy error";
  EXPECT_LT(e1 / exact, 5e-3);
  EXPECT_GT(std::stod(rows[2][4]), 1.0) << "observed order";
  EXPECT_TRUE(fs::exists(dir / "out" / "level_1" / "summary.json"));
}

TEST(StudyConvergence, BadLevelsExitTwo) {
  EXPECT_EQ(run("study convergence cases/demo.toml --levels 3:1 --out /tmp/x"), 2);
  EXPECT_EQ(run("study convergence no_such_case.toml --levels 0:1 --out /tmp/x"), 2);
}

}  // namespace
