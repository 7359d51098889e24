// Tube constriction (issue 6 §2, docs/cases/tube_constriction.md): the neck_shape moments
// on exact round and elliptic cylinders, and a coarse, short version of
// cases/tube_constriction.toml: a clamped tube of radius R0 = ½√(kB/γ) (kB = 2κ, Derényi
// et al. 2002) squeezed by an inward band_pressure on a central band.
#include "memshell/scene/neck_shape.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "memshell/core/log.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/run_case.h"

namespace memshell::scene {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// neck_shape on the limit surface of generated cylinders (interpolating fit: the limit
// surface passes through the vertices, between them it sags inward by O((h/R)^2)).
// ---------------------------------------------------------------------------------------

TEST(NeckShape, RoundCylinderIsRoundWithItsRadius) {
  for (const double R : {2.0, 7.0}) {
    const discretisation::LoopSurface s(mesh::tube(R, 8.0 * R, 0.35 * R));
    const NeckShape n =
        neck_shape(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 4.0 * R, 0.5 * R);
    // The section has the mesh's n-fold symmetry (n = 18): its second-moment tensor is
    // isotropic, so the ratio is 1 to round-off.
    EXPECT_NEAR(n.axis_ratio, 1.0, 1e-9) << "R = " << R;
    // Radius: the sag of the limit surface between the vertices.
    EXPECT_NEAR(n.radius / R, 1.0, 0.02) << "R = " << R;
    EXPECT_NEAR(n.major / R, 1.0, 0.02) << "R = " << R;
  }
}

TEST(NeckShape, EllipticCylinderGivesItsAxisRatio) {
  // x scaled by a/R, y by b/R: an elliptic cylinder with semi-axes a, b, rotated by 30°
  // about the axis (the measure must not depend on the frame).
  const double R = 7.0, L = 56.0;
  for (const double ratio : {1.0, 1.2, 1.6}) {
    mesh::TriangleMesh m = mesh::tube(R, L, 0.35 * R);
    const double c = std::cos(0.5236), sn = std::sin(0.5236);
    for (auto& p : m.positions) {
      const double x = p.x() * ratio, y = p.y();
      p.x() = c * x - sn * y;
      p.y() = sn * x + c * y;
    }
    const discretisation::LoopSurface s(m);
    const NeckShape n =
        neck_shape(s, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 0.5 * L, 0.5 * R);
    EXPECT_NEAR(n.axis_ratio / ratio, 1.0, 2e-3) << "a/b = " << ratio;
    EXPECT_NEAR(n.major / (ratio * R), 1.0, 0.02) << "a/b = " << ratio;
    EXPECT_NEAR(n.minor / R, 1.0, 0.02) << "a/b = " << ratio;
    EXPECT_GE(n.radius, 0.98 * R) << "a/b = " << ratio;
    EXPECT_LE(n.radius, 1.02 * ratio * R) << "a/b = " << ratio;
  }
}

// ---------------------------------------------------------------------------------------
// Fast variant of cases/tube_constriction.toml: the same tube (R0 = 7.071 nm, L = 50 nm,
// clamped ends, mu = 2γ against the initial cylinder) on a coarser mesh (edge 3 nm: 15
// vertices around), five pressures (about 4 s).
// ---------------------------------------------------------------------------------------

constexpr double kR0 = 7.0710678;  // ½√(kB/γ), kB = 20 pN nm = 2κ, γ = 0.1 pN/nm

std::string constriction_case(const std::string& values) {
  return "[case]\nname = \"tube_constriction_fast\"\n"
         "[mesh]\ngenerator = \"tube\"\nradius = 7.0710678\nlength = 50.0\nedge_length = 3.0\n"
         "[material]\nkB = 20.0\n"
         "[material.stabilisation]\nmu = 0.2\nreference = \"initial\"\n"
         "[constraints]\ntension = 0.1\n"
         "[[boundary]]\nloop = \"bottom\"\ncondition = \"clamped\"\n"
         "[[boundary]]\nloop = \"top\"\ncondition = \"clamped\"\n"
         "[[load]]\ntype = \"band_pressure\"\ncenter = [0.0, 0.0, 25.0]\nradius = 7.9056942\n"
         "value = 0.0\n"
         "[continuation]\nparameter = \"load.0.value\"\nvalues = [" +
         values +
         "]\nadaptive = true\n"
         "[output]\nformats = []\nevery = 100\n"
         "[[measure]]\nname = \"radius_mid\"\ntype = \"tube_radius\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 12.5\nbelow_tip = 12.5\n"
         "[[measure]]\nname = \"neck_radius\"\ntype = \"tube_radius\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 24.5\nbelow_tip = 24.5\n"
         "[[measure]]\nname = \"neck_axes\"\ntype = \"neck_axis_ratio\"\naxis = [0.0, 0.0, 1.0]\n"
         "radius = 30.0\nabove_base = 21.4644661\nbelow_tip = 21.4644661\n";
}

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

TEST(TubeConstriction, CoarseTubeKeepsR0ThenPinchesAxisymmetrically) {
  const LoadedCase lc =
      load_case_from_string(constriction_case("0.0, -0.2, -0.4, -0.6, -0.7"), "constriction.toml");
  RunSettings rs;
  rs.out_dir = fs::temp_directory_path() / "memshell_tube_constriction_test";
  fs::remove_all(rs.out_dir);
  fs::create_directories(rs.out_dir);
  rs.threads = 1;
  rs.quiet = true;
  const RunResult r = run_case(lc, rs, Log());
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 5u);
  // Zero pressure: the clamped cylinder of radius R0 is the equilibrium at tension γ.
  // Measured on this mesh: radius_mid 1.0022 R0, neck_radius 0.9984 R0 (case mesh, 2.5 nm:
  // 1.0019 / 0.9987): the limit surface of a 15-gon control polygon against the exact
  // cylinder, below the 1 % of the TubeRadius tests. Bound 0.5 %: about twice that.
  EXPECT_NEAR(measure(steps[0], "radius_mid") / kR0, 1.0, 0.005);
  EXPECT_NEAR(measure(steps[0], "neck_radius") / kR0, 1.0, 0.005);
  // The neck narrows monotonically with the inward pressure (measured 7.060, 4.810, 4.129,
  // 3.722, 3.569 nm) and stays round (the ratio is 1 to 1e-15).
  for (std::size_t k = 1; k < steps.size(); ++k)
    EXPECT_LT(measure(steps[k], "neck_radius"), measure(steps[k - 1], "neck_radius") - 0.1)
        << "step " << k;
  for (const auto& s : steps) EXPECT_NEAR(measure(s, "neck_axes"), 1.0, 1e-6) << s.step;
  // Stable up to -0.6; one negative eigenvalue at -0.7: the located bifurcation (measured
  // p = -0.64158; an axisymmetric axial sliding of the neck, docs/cases/tube_constriction.md;
  // the case mesh has it at -0.8252). Regula falsi stops at 1e-3 of the step: 1e-4 here.
  for (std::size_t k = 0; k < 4; ++k) EXPECT_EQ(steps[k].negative_eigenvalues.value_or(-1), 0);
  EXPECT_EQ(steps[4].negative_eigenvalues.value_or(-1), 1);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points[0];
  EXPECT_EQ(cp.step, 4);
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_TRUE(cp.located);
  EXPECT_NEAR(cp.parameter, -0.6416, 1e-3);
}

}  // namespace
}  // namespace memshell::scene
