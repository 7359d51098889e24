// `memshell run CASE --axisymmetric` on the budding case (i) through the executable: the 1D
// path ends where the bud's neck closes (exit 3, the converged steps kept) and, by arc length,
// passes both folds of the snap-through. Physics of the 1D solver at the closing neck (the
// pinch-off steps take most of the time): label validation; the quick CLI checks of the same
// command are tests/cli/axisymmetric_cli_test.cpp.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "axisymmetric_run.h"

namespace {

namespace fs = std::filesystem;

using memshell::test::column;
using memshell::test::read;
using memshell::test::run_axisymmetric;
using memshell::test::source_case;

fs::path fresh_dir(const std::string& name) { return memshell::test::fresh_dir("axisymmetric_cli_test", name); }

// Budding case (i): the coat grows until the bud's neck closes at r_c = 111.62 nm (the
// library's path: tests/axisymmetric/budding_branch_test.cpp), so the step to 112.838 nm has
// no symmetric shape. The run says so, exits 3 and keeps the converged steps, the last one's
// surface too.
TEST(AxisymmetricRun, BuddingCoatAreaStopsWhereTheNeckCloses) {
  const fs::path dir = fresh_dir("budding_area");
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(run_axisymmetric(source_case("budding_area.toml"), out,
                "--set 'continuation.values=[50.463, 79.788, 100.925, 109.981, 112.838, 115.624]'",
                log),
            3)
      << log;
  EXPECT_NE(log.find("the neck closes"), std::string::npos) << log;
  EXPECT_NE(log.find("pinch-off"), std::string::npos) << log;
  EXPECT_NE(log.find("material.H0_field.radius = 112.838"), std::string::npos) << log;
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(summary["status"], "failed");
  EXPECT_NE(summary["reason"].get<std::string>().find("pinch-off"), std::string::npos);
  ASSERT_EQ(summary["steps"].size(), 4u);
  const auto height = column(out / "history.csv", "bud_height");
  ASSERT_EQ(height.size(), 4u);
  EXPECT_NEAR(height[3], 177.44, 0.1);  // r_c = 109.981 nm, the neck 1.1 nm wide
  EXPECT_TRUE(fs::exists(out / "steps" / "step_0003.vtp"));
  // Where the neck closes, from the message's extrapolation: 111.62 nm on the library's path.
  const std::size_t at = log.find("zero at ");
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_NEAR(std::stod(log.substr(at + 8)), 111.62, 0.05) << log;
}

// continuation.method = "arc_length" drives the 1D pseudo-arc-length path: budding case (i) at
// ten times its tension (gamma = 0.02 pN/nm) folds twice, at r_c = 82.019 and 77.042 nm (the
// sampled turns with steps of at most 1 nm; tests/axisymmetric/budding_branch_test.cpp follows
// the same path in the library). The run passes both folds (the parameter goes back between
// them), records them as limit points (the sampled turns), and ends on the stop value.
// Load stepping over the same values stops at the first fold and says so.
TEST(AxisymmetricRun, ArcLengthFollowsTheBuddingSnapThroughFolds) {
  const fs::path dir = fresh_dir("arc_length");
  std::string text = read(source_case("budding_area.toml"));
  const std::size_t from = text.find("[continuation]"), to = text.find("[solver]");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  text.replace(from, to - from,
               "[continuation]\nparameter = \"material.H0_field.radius\"\n"
               "method = \"arc_length\"\nstart = 25.231\nstop = 90.0\nsteps = 20\n\n"
               "[continuation.arc_length]\nmax_steps = 200\n\n");
  const fs::path case_file = dir / "budding_area_arc.toml";
  std::ofstream(case_file) << text;
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(run_axisymmetric(case_file, out, "--set boundary.0.tension=0.02", log), 0) << log;
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(summary["status"], "converged");
  const auto parameter = column(out / "history.csv", "parameter");
  const auto height = column(out / "history.csv", "bud_height");
  ASSERT_GE(parameter.size(), 10u);
  ASSERT_EQ(height.size(), parameter.size());
  EXPECT_NEAR(parameter.front(), 25.231, 1e-9);
  EXPECT_NEAR(parameter.back(), 90.0, 1e-9);
  std::size_t back = 0;
  for (std::size_t i = 1; i < parameter.size(); ++i) back += parameter[i] < parameter[i - 1];
  EXPECT_GE(back, 2u) << "the parameter never went back";
  const auto& critical = summary["critical_points"];
  ASSERT_EQ(critical.size(), 2u) << summary.dump();
  EXPECT_EQ(critical[0]["type"], "limit_point");
  EXPECT_EQ(critical[1]["type"], "limit_point");
  const double upper = critical[0]["parameter"], lower = critical[1]["parameter"];
  std::printf("folds at r_c = %.4f and %.4f nm (sampled), %zu points\n", upper, lower,
              parameter.size());
  EXPECT_NEAR(upper, 82.02, 0.15);  // measured 82.008 and 77.048 on the default steps
  EXPECT_NEAR(lower, 77.04, 0.15);
  // Between the folds the coat shrinks while the bud keeps rising.
  const int i0 = critical[0]["step"], i1 = critical[1]["step"];
  EXPECT_GT(height[static_cast<std::size_t>(i1)], height[static_cast<std::size_t>(i0)]);
  EXPECT_TRUE(fs::exists(out / "result.pvd"));

  const fs::path stepped = dir / "stepped";
  EXPECT_EQ(run_axisymmetric(source_case("budding_area.toml"), stepped,
                "--set boundary.0.tension=0.02 "
                "--set 'continuation.values=[25.231, 50.463, 71.365, 79.788, 83.683, 90.0]'",
                log),
            3)
      << log;
  const std::string fold = "the symmetric branch folds at material.H0_field.radius = ";
  const std::size_t at = log.find(fold);
  ASSERT_NE(at, std::string::npos) << log;
  EXPECT_NEAR(std::stod(log.substr(at + fold.size())), 82.02, 0.15) << log;  // 81.980 sampled
  EXPECT_EQ(column(stepped / "history.csv", "parameter").size(), 4u);
}

}  // namespace
