// `memshell run CASE --axisymmetric` end to end through the executable: the tether case gives
// Derenyi's plateau, the Piezo case at its first angle gives the library's own u(a) and
// footprint for the same problem, and a case that is not axisymmetric exits 2 naming the key
// with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "axisymmetric_run.h"
#include "memshell/axisymmetric/measures.h"
#include "memshell/axisymmetric/solve.h"

namespace {

namespace fs = std::filesystem;

using memshell::test::column;
using memshell::test::run_axisymmetric;
using memshell::test::source_case;

fs::path fresh_dir(const std::string& name) { return memshell::test::fresh_dir("axisymmetric_cli_test", name); }
using memshell::test::read;

TEST(AxisymmetricRun, TetherForceReachesDerenyisPlateau) {
  const fs::path dir = fresh_dir("tether");
  const fs::path out = dir / "out";
  std::string log;
  // 10 nm steps to 70 nm = 9.9 R0 (the case's 2 nm steps give the same end point).
  ASSERT_EQ(run_axisymmetric(source_case("tube_pulling.toml"), out,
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
      run_axisymmetric(source_case("piezo_footprint.toml"), out,
                       "--set 'continuation.values=[25.0]'", log),
      0)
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
    EXPECT_EQ(run_axisymmetric(source_case(r.case_file), out, r.extra, log), 2)
        << r.case_file << ": " << log;
    EXPECT_NE(log.find(r.key), std::string::npos) << r.case_file << ": " << log;
    EXPECT_FALSE(fs::exists(out)) << r.case_file;
  }
}

}  // namespace
