// Tube pulling (docs/tutorials/tether.md): the tube_radius measure on exact
// cylinders, the rigid displaced patch (select_controls.h), and a coarse, short version of
// cases/tube_pulling.toml checked against Derényi et al. 2002 (f0 = 2π√(kB γ),
// R0 = ½√(kB/γ), kB = 2κ) and against its own rescaled copy (the f ∝ √(kB γ),
// R ∝ √(kB/γ) scaling, exact for the discrete problem when every length scales with R0).
#include "memshell/measures/tube_radius.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;

using measures::TubeRadius;
using measures::tube_radius;
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

// ---------------------------------------------------------------------------------------
// tube_radius on the limit surface of a generated open cylinder (the interpolating fit
// puts the limit surface through the vertices on the cylinder; between them it sags
// inward by O((h/R)^2) of R).
// ---------------------------------------------------------------------------------------

TEST(TubeRadius, CylinderRadiusAndBandArea) {
  for (const double R : {2.0, 7.0, 31.0}) {
    const double length = 8.0 * R, h = 0.5 * R;
    const discretisation::LoopSurface s(mesh::tube(R, length, h));
    const TubeRadius t = tube_radius(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(),
                                     2.0 * R, 2.0 * R);
    EXPECT_NEAR(t.tip_height, length, 1e-6 * length) << "R = " << R;
    EXPECT_NEAR(t.band_low, 2.0 * R, 1e-12);
    EXPECT_NEAR(t.band_high, length - 2.0 * R, 1e-6 * length);
    // 12-13 vertices around: the chord sag (1 - cos(pi/n)) R ~ 3 %, the limit surface
    // between the interpolated vertices sags by less than that.
    EXPECT_NEAR(t.radius / R, 1.0, 0.01) << "R = " << R;
    EXPECT_LT(t.spread / R, 0.01);
    // The band holds the surface between its heights (to the quadrature points' spacing).
    const double band = t.band_high - t.band_low;
    EXPECT_NEAR(t.band_area / (2.0 * kPi * R * band), 1.0, 0.1) << "R = " << R;
  }
}

TEST(TubeRadius, ScalesWithTheGeometryAndIgnoresTheFarPatch) {
  const discretisation::LoopSurface a(mesh::tube(3.0, 24.0, 1.5));
  mesh::TriangleMesh m = mesh::tube(3.0, 24.0, 1.5);
  for (auto& p : m.positions) p *= 2.5;
  const discretisation::LoopSurface b(m);
  const auto ta = tube_radius(a, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 6.0, 6.0);
  const auto tb = tube_radius(b, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 15.0, 15.0);
  EXPECT_NEAR(tb.radius, 2.5 * ta.radius, 1e-9 * tb.radius);
  // Empty band (the tube shorter than above_base + below_tip): radius 0, "no tube yet".
  EXPECT_EQ(tube_radius(a, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 12.0, 12.5).radius,
            0.0);
  // A max_distance below the radius leaves nothing in the band.
  EXPECT_EQ(
      tube_radius(a, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 6.0, 6.0, 1.0).radius,
      0.0);
}

// ---------------------------------------------------------------------------------------
// The coarse tether (runs in ~26 s of one core for both cases below).
// ---------------------------------------------------------------------------------------

struct Tether {
  double kB, gamma;
  double R0() const { return 0.5 * std::sqrt(kB / gamma); }
  double f0() const { return 2.0 * kPi * std::sqrt(kB * gamma); }
};

// cases/tube_pulling.toml in units of R0 on a coarser mesh (centre edge 0.3 R0 instead of
// 0.21 R0, rim edge 1.2 R0 instead of 0.85 R0): pulled to 7 R0 in 14 steps, then held
// for 3 relaxation steps.
std::string tether_case(const Tether& t) {
  const double s = t.R0();
  auto num = [](double x) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", x);
    return std::string(b);
  };
  std::string values;
  for (int k = 0; k <= 14; ++k) values += num(0.5 * k * s) + ", ";
  values += num(7.0 * s) + ", " + num(7.0 * s) + ", " + num(7.0 * s);
  return "[case]\nname = \"tether\"\n"
         "[mesh]\ngenerator = \"disk\"\nradius = " +
         num(4.25 * s) + "\nedge_length = " + num(0.3 * s) + "\nedge_length_outer = " +
         num(1.2 * s) + "\n[material]\nkB = " + num(t.kB) +
         "\n[material.stabilisation]\nmu = " + num(t.gamma) +
         "\nreference = \"previous_step\"\npasses = 3\n[constraints]\ntension = " + num(t.gamma) +
         "\n[[boundary]]\nloop = \"outer\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"displacement\"\ncenter = [0.0, 0.0, 0.0]\nradius = " +
         num(0.7 * s) +
         "\ndirection = [0.0, 0.0, 1.0]\nvalue = 0.0\n"
         "[continuation]\nparameter = \"load.0.value\"\nvalues = [" +
         values +
         "]\n[solver]\nstability = false\n[output]\nformats = []\nevery = 100\n"
         "[[measure]]\ntype = \"displacement\"\nname = \"tip\"\npoint = [0.0, 0.0, 0.0]\n"
         "[[measure]]\ntype = \"reaction_force\"\nname = \"force\"\ncenter = [0.0, 0.0, 0.0]\n"
         "radius = " +
         num(0.7 * s) +
         "\n[[measure]]\ntype = \"reaction_force\"\nname = \"rim_force\"\nloop = \"outer\"\n"
         "[[measure]]\ntype = \"tube_radius\"\nname = \"radius\"\nabove_base = " +
         num(3.0 * s) + "\nbelow_tip = " + num(3.0 * s) +
         "\n"
         // A short band, defined from L > 2 R0 on, for the scaling check of the first steps.
         "[[measure]]\ntype = \"tube_radius\"\nname = \"radius_short\"\nabove_base = " +
         num(1.0 * s) + "\nbelow_tip = " + num(1.0 * s) + "\n";
}

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

RunResult run_tether(const Tether& t, const std::string& tag, std::size_t max_steps = 0) {
  const LoadedCase lc = load_case_from_string(tether_case(t), "tether.toml");
  RunSettings rs;
  rs.out_dir = fs::temp_directory_path() / ("memshell_tube_pulling_test_" + tag);
  fs::remove_all(rs.out_dir);
  fs::create_directories(rs.out_dir);
  rs.threads = 1;
  rs.quiet = true;
  rs.max_steps = max_steps;
  return run_case(lc, rs, Log());
}

TEST(TubePulling, CoarseTetherFollowsDerenyiAndScales) {
  const Tether paper{20.0, 0.1};  // R0 = 7.07 nm, f0 = 8.89 pN
  const RunResult r = run_tether(paper, "paper");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 18u);
  double peak = 0.0;
  for (const auto& s : steps) {
    // The patch moves rigidly: the limit surface at its centre is exactly displaced.
    EXPECT_NEAR(measure(s, "tip"), s.parameter, 1e-9 * paper.R0());
    peak = std::max(peak, -measure(s, "rim_force"));
    // Force balance: what the patch pulls, the rim holds (the difference is the force the
    // previous-step stabilisation still carried at the last pass).
    EXPECT_NEAR(measure(s, "force"), -measure(s, "rim_force"), 0.01 * paper.f0());
  }
  const auto& last = steps.back();
  const double f = -measure(last, "rim_force"), R = measure(last, "radius");
  // The overshoot: the force peaks above its value at 7 R0.
  EXPECT_GT(peak, 1.05 * f);
  // Measured on this coarse mesh (centre edge 0.3 R0, ~520 control points): peak 1.308 f0,
  // f(7 R0) = 0.985 f0 (patch 0.987 f0), R = 1.040 R0 over [3 R0, L - 3 R0]; the full case
  // (centre edge 0.21 R0, 10 R0 long) is within 1 % in force and 3 % in radius
  // (docs/tutorials/tether.md). The tolerances are twice the coarse-mesh errors: they
  // hold the discretisation error of this mesh, and a change in the physics terms, the
  // stabilisation passes or the reaction measure that moves the plateau by more than
  // another 1.5 % of f0 (or the radius by 2 % of R0) fails the test.
  EXPECT_NEAR(f / paper.f0(), 1.0, 0.03);
  record_validation("tether force / f0 at 7 R0", 1.0, "Derényi 2π√(kB γ)",
                    f / paper.f0(), "graded disk, coarse");
  EXPECT_NEAR(R / paper.R0(), 1.0, 0.06);
  record_validation("tether radius / R0 at 7 R0", 1.0, "Derényi ½√(kB/γ)",
                    R / paper.R0(), "graded disk, coarse");

  // The sweep's kB = 100 pN nm, gamma = 3 pN/nm, every length scaled by R0: the reduced
  // curve is the same to the solver tolerance, i.e. f ∝ √(kB γ) and R ∝ √(kB/γ) with
  // exponent 1/2 exactly on the discrete problem.
  const Tether other{100.0, 3.0};
  const RunResult o = run_tether(other, "other", 8);
  ASSERT_EQ(o.summary.steps.size(), 8u) << o.summary.reason;
  EXPECT_GT(measure(o.summary.steps.back(), "radius_short"), 0.0);  // L = 3.5 R0: a band
  for (std::size_t k = 1; k < o.summary.steps.size(); ++k) {
    const auto& a = steps[k];
    const auto& b = o.summary.steps[k];
    EXPECT_NEAR(-measure(b, "rim_force") / other.f0(), -measure(a, "rim_force") / paper.f0(),
                1e-6)
        << "step " << k;
    EXPECT_NEAR(measure(b, "radius_short") / other.R0(),
                measure(a, "radius_short") / paper.R0(), 1e-6)
        << "step " << k;
  }
}

}  // namespace
}  // namespace memshell::scene
