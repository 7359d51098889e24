// The 3D solver against the 1D one on the same problem: each case file (with overrides that
// make the 3D run small) is run by run_case and, read by axisymmetric_case, by
// run_axisymmetric, and the shared measures are compared at the last step:
//  - the Piezo dome at 70 degrees (cases/piezo_footprint.toml, gamma = 0.1 pN/nm, the
//    annulus cut to R = 50 nm, relaxation passes at 70 degrees): u(a) and the footprint;
//  - the tether pulled to 7 R0 (cases/tube_pulling.toml on a coarser mesh): the plateau
//    force and the tube radius;
//  - coat-driven budding, case (ii) (cases/budding_h0.toml on its coarse mesh): the bud
//    height on the symmetric branch, where the 3D run is cheap (H0 up to 0.008 /nm).
// The bounds are about twice the measured 3D discretisation error of these meshes, which the
// printed table shows (docs/axisymmetric.md quotes it); a 1D or 3D change in the physics
// that moves either answer by more fails the test. The 3D runs leave out the stability
// analysis: the shapes are compared, not their inertia.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/log.h"
#include "memshell/scene/axisymmetric_case.h"
#include "memshell/driver/axisymmetric_run.h"
#include "memshell/driver/run_case.h"
#include "memshell/scene/case_file.h"
#include "support/validation_record.h"

namespace memshell::scene {
namespace {

using driver::RunResult;
using driver::RunSettings;
using driver::run_axisymmetric;
using driver::run_case;

namespace fs = std::filesystem;

struct Pair {
  RunResult three_d;
  RunResult one_d;
};

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("memshell_cross_check_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

/// The case file with `set`, solved in 3D and in 1D.
Pair run_both(const std::string& file, const std::vector<std::string>& set,
              const std::string& name) {
  const LoadedCase lc =
      load_case((fs::path(MEMSHELL_SOURCE_DIR) / "cases" / file).string(), set);
  RunSettings rs;
  rs.quiet = true;
  rs.threads = 1;
  Pair p;
  rs.out_dir = fresh(name + "_1d");
  p.one_d = run_axisymmetric(axisymmetric_case(lc), rs, Log());
  rs.out_dir = fresh(name + "_3d");
  p.three_d = run_case(lc, rs, Log());
  return p;
}

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

/// Prints and returns 3D / 1D - 1 of a measure at step k.
double relative(const Pair& p, std::size_t k, const std::string& name) {
  const double a = measure(p.three_d.summary.steps.at(k), name);
  const double b = measure(p.one_d.summary.steps.at(k), name);
  std::printf("%-12s step %zu: 3D %.6f  1D %.6f  3D/1D - 1 = %+.2e\n", name.c_str(), k, a, b,
              a / b - 1.0);
  return a / b - 1.0;
}

TEST(CrossCheck, PiezoSeventyDegreesFootprint) {
  // The case's rim (plain slope penalty) and stabilisation (shear against the previous step),
  // the annulus cut to R = 50 nm on a 4 -> 10 nm mesh, and 70 degrees solved five times: each
  // re-solve relaxes the shear stabilisation's pull towards the previous state (u(a) 9.3783,
  // 9.7232, 9.7541, 9.7575, 9.7583 nm). Measured 3D/1D - 1 at the last: u(a) -0.28 % (against
  // 9.7856 nm), footprint +0.03 % (30.2955 against 30.2850 nm). After the first 70 degree
  // solve u(a) is still 4.2 % low, and with the shear referred to the initial state
  // (mu = 0.2 pN/nm, the augmented rim) 7.5 % low: the in-plane stiffness holds the dome down.
  const Pair p = run_both("piezo_footprint.toml",
                          {"mesh.outer=50.0", "mesh.edge_length=4.0", "mesh.edge_length_outer=10.0",
                           "continuation.values=[25.0, 50.0, 70.0, 70.0, 70.0, 70.0, 70.0]",
                           "solver.stability=false", "output.formats=[]"},
                          "piezo");
  ASSERT_TRUE(p.three_d.converged) << p.three_d.summary.reason;
  ASSERT_TRUE(p.one_d.converged) << p.one_d.summary.reason;
  EXPECT_LT(std::abs(relative(p, 6, "z_outer")), 0.006);
  record_validation("Piezo 70°: z_outer = −u(a), 3D against 1D (nm)",
                    measure(p.one_d.summary.steps.at(6), "z_outer"), "axisymmetric solver",
                    measure(p.three_d.summary.steps.at(6), "z_outer"),
                    "annulus 11..50 nm, 4 → 10 nm");
  EXPECT_LT(std::abs(relative(p, 6, "footprint")), 0.002);
  record_validation("Piezo 70°: footprint, 3D against 1D (nm)",
                    measure(p.one_d.summary.steps.at(6), "footprint"), "axisymmetric solver",
                    measure(p.three_d.summary.steps.at(6), "footprint"),
                    "annulus 11..50 nm, 4 → 10 nm");
  // The first 70 degree solve is measurably off: the passes are what the agreement needs.
  EXPECT_LT(relative(p, 2, "z_outer"), -0.02);
}

TEST(CrossCheck, PiezoSeventyDegreesFootprintAtALowerTension) {
  // The same at gamma = 0.05 pN/nm (lambda = 17.3 nm) on an annulus cut to R = 60 nm.
  // Measured 3D/1D - 1 at the last solve: u(a) -0.22 % (12.286963 against 12.313952 nm),
  // footprint -0.083 % (36.666995 against 36.697423 nm); 54 s CPU.
  const Pair p = run_both("piezo_footprint.toml",
                          {"constraints.tension=0.05", "mesh.outer=60.0", "mesh.edge_length=4.0",
                           "mesh.edge_length_outer=10.0",
                           "continuation.values=[25.0, 50.0, 70.0, 70.0, 70.0, 70.0, 70.0]",
                           "solver.stability=false", "output.formats=[]"},
                          "piezo_g0.05");
  ASSERT_TRUE(p.three_d.converged) << p.three_d.summary.reason;
  ASSERT_TRUE(p.one_d.converged) << p.one_d.summary.reason;
  EXPECT_LT(std::abs(relative(p, 6, "z_outer")), 0.006);
  EXPECT_LT(std::abs(relative(p, 6, "footprint")), 0.002);
}

TEST(CrossCheck, TetherPlateauForceAndRadius) {
  // cases/tube_pulling.toml on a coarser mesh (centre edge 2.1 nm = 0.3 R0, rim edge 8.5 nm),
  // pulled to 70 nm = 9.9 R0 in steps of 5 nm and held for two more. Measured 3D/1D - 1:
  // force on the patch +0.21 % (8.90500 against 8.88646 pN; the 1D one is 1.00008 f0), on the
  // rim -0.06 %, tube radius +1.16 % (7.1409 against 7.0588 nm).
  std::string values = "continuation.values=[";
  for (int k = 0; k <= 14; ++k) values += std::to_string(5 * k) + ", ";
  values += "70, 70]";
  const Pair p = run_both("tube_pulling.toml",
                          {"mesh.edge_length=2.1", "mesh.edge_length_outer=8.5", values,
                           "solver.stability=false", "output.formats=[]", "output.every=100"},
                          "tether");
  ASSERT_TRUE(p.three_d.converged) << p.three_d.summary.reason;
  ASSERT_TRUE(p.one_d.converged) << p.one_d.summary.reason;
  const std::size_t last = p.one_d.summary.steps.size() - 1;
  EXPECT_LT(std::abs(relative(p, last, "force")), 0.005);
  record_validation("tether force at 9.9 R0, 3D against 1D (pN)",
                    measure(p.one_d.summary.steps.at(last), "force"), "axisymmetric solver",
                    measure(p.three_d.summary.steps.at(last), "force"), "graded disk 2.1 → 8.5 nm");
  EXPECT_LT(std::abs(relative(p, last, "rim_force")), 0.005);
  EXPECT_LT(std::abs(relative(p, last, "radius")), 0.025);
  record_validation("tether radius at 9.9 R0, 3D against 1D (nm)",
                    measure(p.one_d.summary.steps.at(last), "radius"), "axisymmetric solver",
                    measure(p.three_d.summary.steps.at(last), "radius"),
                    "graded disk 2.1 → 8.5 nm");
}

TEST(CrossCheck, BuddingHeightOnTheSymmetricBranch) {
  // The 3D budding tests' coarse mesh (16 -> 64 nm, coat edge w = 20 nm), H0 = 0 .. 0.008 in
  // four steps (the last bud 76 nm high, h(0.008) / h(0.002) = 4.063 in 1D: past the linear
  // regime). Measured
  // 3D/1D - 1: bud height -0.062 %, -0.064 %, -0.077 %, -0.104 % (76.2942 against 76.3737 nm
  // at 0.008); coat area +0.033 % .. -0.017 %. No stability analysis in 3D (the test compares
  // shapes; the inertia and eigenpairs of every step were 40 % of the run).
  const Pair p = run_both("budding_h0.toml",
                          {"mesh.edge_length=16.0", "mesh.edge_length_outer=64.0",
                           "material.H0_field.width=20.0", "continuation.stop=0.008",
                           "continuation.steps=4", "solver.stability=false", "output.formats=[]"},
                          "budding");
  ASSERT_TRUE(p.three_d.converged) << p.three_d.summary.reason;
  ASSERT_TRUE(p.one_d.converged) << p.one_d.summary.reason;
  for (std::size_t k = 1; k < p.one_d.summary.steps.size(); ++k) {
    EXPECT_LT(std::abs(relative(p, k, "bud_height")), 0.002);
    record_validation("bud height (nm), 3D against 1D, step " + std::to_string(k),
                      measure(p.one_d.summary.steps.at(k), "bud_height"), "axisymmetric solver",
                      measure(p.three_d.summary.steps.at(k), "bud_height"), "disk 16 → 64 nm");
    EXPECT_LT(std::abs(relative(p, k, "coat_area")), 0.002);
  }
}

}  // namespace
}  // namespace memshell::scene
