// `memshell run CASE --axisymmetric` end to end through the executable: the tether case gives
// Derenyi's plateau, the Piezo case at its first angle gives the library's own u(a) and
// footprint for the same problem, and a case that is not axisymmetric exits 2 naming the key
// with nothing written.
#include <gtest/gtest.h>

#include "cli_fixture.h"

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "csv_rows.h"
#include "memshell/axisymmetric/measures.h"
#include "memshell/axisymmetric/solve.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) { return memshell::test::fresh_dir("axisymmetric_cli_test", name); }
using memshell::test::read;

fs::path source_case(const std::string& name) {
  return fs::path(MEMSHELL_SOURCE_DIR) / "cases" / name;
}

/// `memshell run case --axisymmetric --out out --quiet extra`; the exit code, output in log.
int run(const fs::path& case_file, const fs::path& out, const std::string& extra,
        std::string& log) {
  const fs::path log_file = out.parent_path() / (out.filename().string() + ".log");
  const std::string cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" + case_file.string() +
                          "\" --axisymmetric --out \"" + out.string() + "\" --quiet " + extra +
                          " > \"" + log_file.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  log = read(log_file);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/// The column of history.csv named `name`, as numbers.
std::vector<double> column(const fs::path& csv, const std::string& name) {
  const auto rows = memshell::test::csv_rows(csv);
  std::vector<double> out;
  if (rows.empty()) return out;
  std::size_t c = 0;
  while (c < rows[0].size() && rows[0][c] != name) ++c;
  if (c == rows[0].size()) return out;
  for (std::size_t i = 1; i < rows.size(); ++i) out.push_back(std::stod(rows[i][c]));
  return out;
}

TEST(AxisymmetricRun, TetherForceReachesDerenyisPlateau) {
  const fs::path dir = fresh_dir("tether");
  const fs::path out = dir / "out";
  std::string log;
  // 10 nm steps to 70 nm = 9.9 R0 (the case's 2 nm steps give the same end point).
  ASSERT_EQ(run(source_case("tube_pulling.toml"), out,
                "--set 'continuation.values=[0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0]'", log),
            0)
      << log;
  for (const char* f : {"summary.json", "history.csv", "result.pvd", "steps/step_0007.vtp"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  const auto summary = nlohmann::json::parse(read(out / "summary.json"));
  EXPECT_EQ(summary["status"], "converged");
  EXPECT_EQ(summary["case"], "tube_pulling");
  ASSERT_EQ(summary["steps"].size(), 8u);

  const double kB = 20.0, gamma = 0.1;
  const double f0 = 2.0 * std::numbers::pi * std::sqrt(kB * gamma);
  const double R0 = 0.5 * std::sqrt(kB / gamma);
  const fs::path csv = out / "history.csv";
  const auto parameter = column(csv, "parameter");
  const auto force = column(csv, "force");
  const auto rim = column(csv, "rim_force");
  const auto tip = column(csv, "tip");
  const auto radius = column(csv, "radius");
  ASSERT_EQ(force.size(), 8u);
  ASSERT_EQ(rim.size(), 8u);
  ASSERT_EQ(tip.size(), 8u);
  ASSERT_EQ(radius.size(), 8u);
  EXPECT_NEAR(force[0], 0.0, 1e-9);  // flat
  for (std::size_t i = 0; i < force.size(); ++i) {
    EXPECT_NEAR(tip[i], parameter[i], 1e-9);
    EXPECT_NEAR(rim[i], -force[i], 1e-12 * f0);
  }
  // The overshoot, then the plateau at 9.9 R0.
  EXPECT_GT(*std::max_element(force.begin(), force.end()), 1.2 * f0);
  std::printf("f(70 nm) / f0 = %.8f, radius / R0 = %.6f\n", force.back() / f0, radius.back() / R0);
  EXPECT_NEAR(force.back() / f0, 1.0, 5e-3);
  EXPECT_NEAR(radius.back() / R0, 1.0, 5e-3);
}

TEST(AxisymmetricRun, PiezoFirstAngleMatchesTheLibrary) {
  const fs::path dir = fresh_dir("piezo");
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(
      run(source_case("piezo_footprint.toml"), out, "--set 'continuation.values=[25.0]'", log), 0)
      << log;
  const fs::path csv = out / "history.csv";
  const auto z_outer = column(csv, "z_outer");
  const auto footprint = column(csv, "footprint");
  const auto rim_m3 = column(csv, "rim_m3");
  ASSERT_EQ(z_outer.size(), 1u);
  ASSERT_EQ(footprint.size(), 1u);
  ASSERT_EQ(rim_m3.size(), 1u);
  EXPECT_EQ(rim_m3[0], 0.0);

  // The same problem through the library, as docs/axisymmetric.md describes the Piezo annulus.
  namespace ax = memshell::axisymmetric;
  ax::Problem p;
  p.kB = 30.0;
  p.tension = 0.1;
  p.inner.r = 11.0;
  p.inner.z = 0.0;
  p.inner.psi = -25.0 * std::numbers::pi / 180.0;
  p.outer.r = 200.0;
  ax::SolveOptions o;
  o.tolerance = 1e-6;
  const ax::Problem flat = ax::with_load(p, ax::Load::inner_angle, 0.0);
  const ax::Solution s0 = ax::solve_axisymmetric(flat, o);
  ASSERT_TRUE(s0.converged) << s0.reason;
  const ax::Solution s = ax::solve_axisymmetric(p, s0, o);
  ASSERT_TRUE(s.converged) << s.reason;
  const double u_a = -s.z[s.z.size() - 1];
  std::printf("u(a) = %.6f nm (library %.6f), footprint %.5f nm (library %.5f)\n", -z_outer[0], u_a,
              footprint[0], ax::footprint_radius(s, 0.1));
  EXPECT_GT(u_a, 1.0);
  EXPECT_NEAR(-z_outer[0], u_a, 1e-6 * u_a);
  EXPECT_NEAR(footprint[0], ax::footprint_radius(s, 0.1), 1e-6 * footprint[0]);
}

// Budding case (i): the coat grows until the bud's neck closes at r_c = 111.62 nm (the
// library's path: tests/axisymmetric/budding_branch_test.cpp), so the step to 112.838 nm has
// no symmetric shape. The run says so, exits 3 and keeps the converged steps, the last one's
// surface too.
TEST(AxisymmetricRun, BuddingCoatAreaStopsWhereTheNeckCloses) {
  const fs::path dir = fresh_dir("budding_area");
  const fs::path out = dir / "out";
  std::string log;
  ASSERT_EQ(run(source_case("budding_area.toml"), out,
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
  ASSERT_EQ(run(case_file, out, "--set boundary.0.tension=0.02", log), 0) << log;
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
  EXPECT_EQ(run(source_case("budding_area.toml"), stepped,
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

TEST(AxisymmetricRun, NonAxisymmetricCasesExitTwoNamingTheKey) {
  const fs::path dir = fresh_dir("refused");
  struct Refusal {
    std::string case_file, extra, key;
  };
  const Refusal refusals[] = {
      {"vesicle_pear.toml", "", "mesh.file"},
      {"tube_pulling.toml", "--set 'load.0.center=[3.0, 0.0, 0.0]'", "load[0].center"},
      {"tube_pulling_force.toml", "", "load[0].type"},
      {"piezo_footprint.toml", "--set 'boundary.1.direction=[1.0, 0.0, 0.0]'",
       "boundary[1].direction"},
  };
  int k = 0;
  for (const auto& r : refusals) {
    const fs::path out = dir / ("out" + std::to_string(k++));
    std::string log;
    EXPECT_EQ(run(source_case(r.case_file), out, r.extra, log), 2) << r.case_file << ": " << log;
    EXPECT_NE(log.find(r.key), std::string::npos) << r.case_file << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << r.case_file;
  }
}

}  // namespace
