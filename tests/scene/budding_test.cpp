// Coat-driven budding (cases/budding_area.toml, cases/budding_h0.toml,
// docs/tutorials/budding.md), fast variants on a coarse graded disk (edge 16 -> 64 nm, tanh
// width 20 nm so that the coat edge spans more than one element):
//  - case (ii) at small H0 against the linear (Monge) response of a tensed membrane to a
//    spontaneous-curvature patch: bud height, energy, linearity in H0, and the coat area;
//  - case (i) at the paper's H0 = 0.02 nm^-1 with a growing coat: the bud rises with the
//    coat, the cap's curvature stays at H0, the coat keeps its area, and bending relaxes
//    nearly all of the flat coat's energy (low tension: the neck is close to a minimal
//    surface).
// Both in the paper's model: local area J = 1, the rim held along z only and pulled by the
// reservoir's tension (tests/scene/sliding_rim_test.cpp).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include "memshell/core/log.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

constexpr double pi = std::numbers::pi;

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

// The coat profile of the case files: chi(r) = 1/2 (1 - tanh((r - rc)/w)).
double coat(double r, double rc, double w) { return 0.5 * (1.0 - std::tanh((r - rc) / w)); }

struct MongeBud {
  double height = 0.0;  ///< h(0), nm
  double energy = 0.0;  ///< E - gamma pi R^2, pN nm
};

// Linear (Monge) response of a flat disk of radius R, tension gamma, held with zero slope
// at the rim, to H0(r) = H0_in chi(r). With h the height over the plane and memshell's sign
// (normal +z, H = +1/R on a sphere: H = -1/2 lap h), the energy to second order is
//   E - gamma pi R^2 = int [ kB (1/2 lap h + H0)^2 + gamma/2 |grad h|^2 ] dA,
// whose Euler-Lagrange equation lap [ kB/2 lap h - gamma h + kB H0 ] = 0, regular at r = 0,
// integrates once to
//   lap h - h / lambda^2 = -2 H0(r) + c,     lambda^2 = kB / (2 gamma),
// with the constant c and h(R) = h'(R) = 0 (the slope condition of the rim). Solved by
// second-order finite differences on N intervals (c is one more unknown); the energy by the
// trapezoidal rule. N = 4000 (dr = 0.1 nm): the discretisation error is far below the 2 %
// bounds of the test (halving N changes h(0) by < 1e-5 relative).
MongeBud monge_bud(double H0_in, double rc, double w, double kB, double gamma, double R,
                   int N = 4000) {
  const double l2 = kB / (2.0 * gamma), d = R / N;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(N + 2);
  const int c = N + 1;
  auto H0 = [&](int i) { return H0_in * coat(i * d, rc, w); };
  // r = 0: lap h = 4 (h1 - h0) / d^2 (axisymmetric).
  t.emplace_back(0, 0, -4.0 / (d * d) - 1.0 / l2);
  t.emplace_back(0, 1, 4.0 / (d * d));
  t.emplace_back(0, c, -1.0);
  b[0] = -2.0 * H0(0);
  for (int i = 1; i < N; ++i) {
    const double r = i * d;
    t.emplace_back(i, i - 1, 1.0 / (d * d) - 1.0 / (2.0 * r * d));
    t.emplace_back(i, i, -2.0 / (d * d) - 1.0 / l2);
    t.emplace_back(i, i + 1, 1.0 / (d * d) + 1.0 / (2.0 * r * d));
    t.emplace_back(i, c, -1.0);
    b[i] = -2.0 * H0(i);
  }
  t.emplace_back(N, N, 1.0);  // h(R) = 0
  t.emplace_back(c, N, 3.0 / (2.0 * d));  // h'(R) = 0, one-sided second order
  t.emplace_back(c, N - 1, -4.0 / (2.0 * d));
  t.emplace_back(c, N - 2, 1.0 / (2.0 * d));
  Eigen::SparseMatrix<double> A(N + 2, N + 2);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  const Eigen::VectorXd x = lu.solve(b);
  MongeBud out;
  out.height = x[0];
  // Energy density at the nodes; lap h from the equation itself (exact for the discrete
  // solution): 1/2 lap h + H0 = 1/2 (h / lambda^2 + c).
  double E = 0.0;
  for (int i = 0; i <= N; ++i) {
    const double r = i * d;
    const double slope = i == 0 || i == N ? 0.0 : (x[i + 1] - x[i - 1]) / (2.0 * d);
    const double m = 0.5 * (x[i] / l2 + x[c]);
    const double f = (kB * m * m + 0.5 * gamma * slope * slope) * 2.0 * pi * r;
    E += (i == 0 || i == N ? 0.5 : 1.0) * f * d;
  }
  out.energy = E;
  return out;
}

// The coat area of the flat reference disk, int 2 pi r chi dr normalised as the measure does.
double flat_coat_area(double rc, double w, double R) {
  const int n = 40000;
  const double d = R / n, lo = coat(R, rc, w), hi = coat(0.0, rc, w);
  double a = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * d;
    a += (i == 0 || i == n ? 0.5 : 1.0) * 2.0 * pi * r * (coat(r, rc, w) - lo) / (hi - lo) * d;
  }
  return a;
}

RunResult run_coarse(const std::string& file, std::vector<std::string> sets,
                     const std::string& dir) {
  namespace fs = std::filesystem;
  // No stability analysis and no mesh files: these tests read the steps' measures and
  // energies only (the inertia and Lanczos eigenpairs of every step were 40 % of the run).
  sets.insert(sets.begin(), {"mesh.edge_length=16.0", "mesh.edge_length_outer=64.0",
                             "material.H0_field.width=20.0", "solver.stability=false",
                             "output.formats=[]", "output.refine=0"});
  const LoadedCase lc = load_case((fs::path(MEMSHELL_SOURCE_DIR) / "cases" / file).string(), sets);
  RunSettings rs;
  rs.out_dir = fs::temp_directory_path() / dir;
  fs::remove_all(rs.out_dir);
  fs::create_directories(rs.out_dir);
  rs.quiet = true;
  rs.threads = 1;
  return run_case(lc, rs, Log());
}

TEST(BuddingMonge, LinearResponseIsLinearAndRegularAtTheCentre) {
  // The reference itself: h(0) is linear in H0 and positive (the bud rises along +z for
  // H0 > 0), the energy quadratic, and a finer grid changes neither.
  const MongeBud a = monge_bud(1e-3, 80, 20, 320, 0.002, 400);
  const MongeBud b = monge_bud(2e-3, 80, 20, 320, 0.002, 400);
  const MongeBud f = monge_bud(1e-3, 80, 20, 320, 0.002, 400, 8000);
  EXPECT_GT(a.height, 0.0);
  EXPECT_NEAR(b.height, 2.0 * a.height, 1e-9 * a.height);
  EXPECT_NEAR(b.energy, 4.0 * a.energy, 1e-9 * a.energy);
  EXPECT_NEAR(f.height, a.height, 1e-5 * a.height);
  EXPECT_NEAR(f.energy, a.energy, 1e-4 * a.energy);
  // Without tension the far field cannot hold the bud down less than with it: more tension,
  // lower bud (the decay length shrinks).
  EXPECT_LT(monge_bud(1e-3, 80, 20, 320, 0.02, 400).height, a.height);
}

TEST(BuddingH0Case, SmallSpontaneousCurvatureMatchesMonge) {
  // Case (ii) at H0 = 0, 5e-4, 1e-3 nm^-1 (max slope 0.067 at 1e-3: geometric nonlinearity
  // O(slope^2) ~ 0.5 %), in the paper's model: local area J = 1, the rim sliding in along
  // its plane, pulled by the reservoir's tension (frame_tension.h). The Monge energy
  // int kB (H - H0)^2 + gamma/2 |grad h|^2 is then bending + gamma (the projected area the rim
  // gave up). Measured (coarse mesh, once subdivided, 4089 dofs): h(0) 0.06 % / 0.04 % below
  // Monge, energy 0.44 % / 0.34 % above, h(1e-3)/h(5e-4) = 2.0004 (the held rim with the
  // tension gamma A on a free-area membrane gave -0.63 % and -0.25 %). The bounds (1 %, 2 %,
  // 1 %) leave room for the mesh and the stabilisation but not for a wrong sign, a factor 2
  // in kB = 2 kappa or in H = (c1 + c2)/2, or a tension that does not act.
  const RunResult r = run_coarse("budding_h0.toml",
                                 {"continuation.stop=0.001", "continuation.steps=2"},
                                 "memshell_budding_h0_test");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 3u);
  const double E_flat = r.summary.steps[0].energy.total;  // -gamma A_e of the flat disk
  EXPECT_NEAR(measure(r.summary.steps[0], "bud_height"), 0.0, 1e-9);
  for (std::size_t i = 1; i < 3; ++i) {
    const auto& s = r.summary.steps[i];
    const MongeBud m = monge_bud(s.parameter, 80, 20, 320, 0.002, 400);
    SCOPED_TRACE("H0 = " + std::to_string(s.parameter));
    const double h = measure(s, "bud_height"), dE = s.energy.total - E_flat;
    EXPECT_NEAR(h, m.height, 0.01 * m.height);
    record_validation("bud height h(0) (nm) at H0 = " + std::to_string(s.parameter), m.height,
                      "Monge, finite differences", h, "disk 16 → 64 nm, 4089 dofs");
    EXPECT_NEAR(dE, m.energy, 0.02 * m.energy);
    record_validation("bud energy ΔE (pN nm) at H0 = " + std::to_string(s.parameter), m.energy,
                      "Monge, finite differences", dE, "disk 16 → 64 nm, 4089 dofs");
    // The spherical-cap bound: the coat cannot bend more than H0 in the linear regime.
    EXPECT_LT(measure(s, "max_H"), s.parameter);
    EXPECT_GT(measure(s, "max_H"), 0.8 * s.parameter);
    std::cout << "H0 " << s.parameter << ": h(0) " << h << " (Monge " << m.height << "), dE "
              << dE << " (Monge " << m.energy << "), delta_h_med " << measure(s, "delta_h_med")
              << ", coat area " << measure(s, "coat_area") << "\n";
  }
  const double h1 = measure(r.summary.steps[1], "bud_height");
  const double h2 = measure(r.summary.steps[2], "bud_height");
  EXPECT_NEAR(h2 / h1, 2.0, 0.02);
  // The coat keeps its protein-covered area: J = 1 holds the material's area (measured
  // 21147.0 and 21146.8 nm²; without the local constraint it shrank by 0.14 % and 0.76 %).
  const double A_flat = flat_coat_area(80, 20, 400);
  for (std::size_t i = 1; i < 3; ++i)
    EXPECT_NEAR(measure(r.summary.steps[i], "coat_area"), A_flat, 5e-4 * A_flat);
  // Axisymmetric (linear response to an axisymmetric coat): the mesh's irregularity alone
  // gives delta_h_median 0.07 here; the phase diagram's threshold for "broken symmetry" is
  // higher (docs/tutorials/budding.md).
  for (std::size_t i = 1; i < 3; ++i) EXPECT_LT(measure(r.summary.steps[i], "delta_h_med"), 0.15);
}

TEST(BuddingAreaCase, BudRisesWithTheCoatAtThePapersH0) {
  // Case (i), H0 = 0.02 nm^-1, coat radius 30, 50, 70 nm (areas 0.28, 0.79, 1.54 e4 nm^2),
  // in the paper's model (local area, sliding rim pulled by gamma). Measured (coarse mesh):
  // bud height 50.0, 99.8, 161.7 nm; max H 0.0184, 0.0194, 0.0200; bending energy 3.7,
  // 15.0, 29.5 pN nm against 515..2104 pN nm for the flat coat; the coat keeps its area
  // (4030, 8945, 16435 nm^2). Without the local constraint the coat shrank to 3000..5200 nm^2
  // and the bud stalled at 38..61 nm (docs/tutorials/budding.md).
  const RunResult r = run_coarse("budding_area.toml", {"continuation.values=[30.0, 50.0, 70.0]"},
                                 "memshell_budding_area_test");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 3u);
  double previous = 0.0;
  for (const auto& s : r.summary.steps) {
    SCOPED_TRACE("coat radius " + std::to_string(s.parameter));
    const double h = measure(s, "bud_height");
    EXPECT_GT(h, previous + 1.0);  // grows monotonically with the coat
    previous = h;
    // The cap is a sphere of curvature about H0 (at most H0: the uncoated neck pulls it
    // flatter, never rounder); well above H0/2 once the coat has budded.
    EXPECT_LT(measure(s, "max_H"), 1.02 * 0.02);
    EXPECT_GT(measure(s, "max_H"), 0.85 * 0.02);
    // Low tension (lambda = 283 nm): the bud relaxes almost all of the flat coat's bending
    // energy kB H0^2 A_coat; less than 5 % is left.
    const double flat = 320.0 * 0.02 * 0.02 * flat_coat_area(s.parameter, 20, 400);
    EXPECT_LT(s.energy.bending, 0.05 * flat);
    // The coat keeps its protein-covered area (J = 1 on the material): measured +0.23 %,
    // +0.02 %, -0.04 % against the analytic flat-disk value, the measure's own quadrature
    // of the tanh edge (width 20 nm) on this mesh.
    EXPECT_NEAR(measure(s, "coat_area"), flat_coat_area(s.parameter, 20, 400),
                5e-3 * flat_coat_area(s.parameter, 20, 400));
    std::cout << "r_c " << s.parameter << ": bud height " << h << ", max H "
              << measure(s, "max_H") << ", E_bending " << s.energy.bending << " (flat coat "
              << flat << "), coat area " << measure(s, "coat_area") << " (reference "
              << flat_coat_area(s.parameter, 20, 400) << "), delta_h_med "
              << measure(s, "delta_h_med") << "\n";
  }
}

}  // namespace
}  // namespace memshell::scene
