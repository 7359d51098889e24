// Piezo1 dome footprint (cases/piezo_footprint.toml, docs/tutorials/piezo.md):
//  - the measures on analytic height fields: footprint radius of an exponential profile,
//    non-axisymmetry (range and m = 3 amplitude) of u0 f(r) (1 + eps cos 3 theta);
//  - the linear Monge reference satisfies its equation and boundary conditions and tends to
//    the infinite-membrane K0 solution;
//  - the fast variant of the case (phi = 5 degrees, R = 100 nm, coarse graded mesh, two
//    tensions): rim displacement and footprint radius within 1 % of the Monge solution with
//    the same boundary conditions, and the footprint shrinks as the tension grows.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "memshell/core/log.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/checkpoint.h"
#include "memshell/measures/footprint_radius.h"
#include "memshell/measures/height_field.h"
#include "scene/monge_annulus.h"
#include "memshell/measures/rim_asymmetry.h"
#include "memshell/driver/run_case.h"
#include "scene/run_test_helpers.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;

using measures::Footprint;
using measures::HeightField;
using measures::RimAsymmetry;
using measures::footprint_radius;
using measures::rim_asymmetry;
namespace {

constexpr double pi = std::numbers::pi;

// A fine annulus a..R with z = f(x, y).
template <class F>
mesh::TriangleMesh shaped_annulus(double a, double R, double h, F f) {
  mesh::TriangleMesh m = mesh::annulus(a, R, h, 4 * h);
  for (auto& x : m.positions) x.z() = f(x.x(), x.y());
  return m;
}

TEST(PiezoMeasures, HeightFieldInterpolatesInsideAndIsEmptyOutside) {
  const auto m = shaped_annulus(2.0, 10.0, 0.25, [](double x, double y) { return 3 * x - y + 1; });
  const HeightField f(m);
  // A linear field is reproduced exactly by the linear interpolation.
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{3, 0}, {-5, 4}, {0, -9.5}})
    EXPECT_NEAR(*f.height(x, y), 3 * x - y + 1, 1e-9);
  EXPECT_FALSE(f.height(0.0, 0.0));   // the hole
  EXPECT_FALSE(f.height(11.0, 0.0));  // outside
}

TEST(PiezoMeasures, FootprintOfAnExponentialProfile) {
  // u = u0 exp(-(r - a)/l) (+ a constant reference height): u/u0 = 0.1 at r = a + l ln 10.
  const double a = 10, R = 60, l = 6, u0 = 2.5, z_ref = -1.0;
  const auto m = shaped_annulus(a, R, 0.3, [&](double x, double y) {
    return z_ref + u0 * std::exp(-(std::hypot(x, y) - a) / l);
  });
  const HeightField f(m);
  const Footprint fp = footprint_radius(f, Eigen::Vector2d::Zero(), a, R, z_ref, u0, 0.1);
  const double exact = a + l * std::log(10.0);
  EXPECT_EQ(fp.rays, 64);
  // Linear interpolation of a convex profile on ~0.3..1 nm triangles: well below 0.5 %.
  EXPECT_NEAR(fp.mean, exact, 5e-3 * exact);
  EXPECT_LT(fp.max - fp.min, 5e-3 * exact);
  // Fraction 0.5: r = a + l ln 2; and a negative u0 (a dome pulling down) is the same.
  const auto neg = shaped_annulus(a, R, 0.3, [&](double x, double y) {
    return -u0 * std::exp(-(std::hypot(x, y) - a) / l);
  });
  const Footprint half =
      footprint_radius(HeightField(neg), Eigen::Vector2d::Zero(), a, R, 0.0, -u0, 0.5);
  EXPECT_NEAR(half.mean, a + l * std::log(2.0), 5e-3 * a);
}

TEST(PiezoMeasures, FootprintOfAnOffCentreTrefoil) {
  // Rays see the footprint vary as the profile's length scale does with angle.
  const double a = 10, R = 50, eps = 0.2;
  const Eigen::Vector2d c(3.0, -2.0);
  auto l_of = [&](double t) { return 5.0 * (1 + eps * std::cos(3 * t)); };
  mesh::TriangleMesh m = mesh::annulus(a, R, 0.3, 1.2);
  for (auto& x : m.positions) {
    x.head<2>() += c;
    const Eigen::Vector2d d = x.head<2>() - c;
    x.z() = std::exp(-(d.norm() - a) / l_of(std::atan2(d.y(), d.x())));
  }
  const Footprint fp = footprint_radius(HeightField(m), c, a, R, 0.0, 1.0, 0.1);
  EXPECT_NEAR(fp.min, a + 5.0 * (1 - eps) * std::log(10.0), 0.05);
  EXPECT_NEAR(fp.max, a + 5.0 * (1 + eps) * std::log(10.0), 0.05);
  EXPECT_NEAR(fp.mean, a + 5.0 * std::log(10.0), 0.05);  // the mean of cos 3t over 64 rays is 0
}

TEST(PiezoMeasures, RimAsymmetryOfAThreeFoldShape) {
  const double a = 10, R = 40, eps = 0.05, u0 = 1.5;
  const auto m = shaped_annulus(a, R, 0.3, [&](double x, double y) {
    const double r = std::hypot(x, y), t = std::atan2(y, x);
    return u0 * std::exp(-(r - a) / 5.0) * (1 + eps * std::cos(3 * t));
  });
  const HeightField f(m);
  const RimAsymmetry s = rim_asymmetry(f, Eigen::Vector2d::Zero(), a + 1.0, 0.0);
  const double u_mean = u0 * std::exp(-1.0 / 5.0);
  EXPECT_EQ(s.samples, 360);
  EXPECT_NEAR(s.mean, u_mean, 2e-3 * u_mean);
  EXPECT_NEAR(s.range, 2 * eps, 2e-3);
  EXPECT_NEAR(s.modes[3], eps, 1e-3);
  EXPECT_NEAR(s.modes[0], 1.0, 1e-12);
  for (int mode : {1, 2, 4, 5}) EXPECT_LT(s.modes[mode], 1e-3) << mode;
  // Axisymmetric: zero up to the interpolation.
  const auto round = shaped_annulus(a, R, 0.3, [&](double x, double y) {
    return u0 * std::exp(-(std::hypot(x, y) - a) / 5.0);
  });
  const RimAsymmetry z = rim_asymmetry(HeightField(round), Eigen::Vector2d::Zero(), a + 1.0, 0.0);
  EXPECT_LT(z.range, 2e-3);
  EXPECT_LT(z.modes[3], 1e-4);
}

// Axisymmetric Laplacian of h by central differences.
double laplacian(const MongeAnnulus& m, double r, double d) {
  return (m.height(r + d) - 2 * m.height(r) + m.height(r - d)) / (d * d) +
         (m.height(r + d) - m.height(r - d)) / (2 * d) / r;
}

TEST(PiezoMonge, SolutionMeetsItsBoundaryConditions) {
  const double a = 11, R = 80, kB = 30, gamma = 0.1, s = -std::tan(5 * pi / 180);
  for (auto outer : {MongeAnnulus::Outer::roller, MongeAnnulus::Outer::clamped}) {
    const MongeAnnulus m = solve_monge_annulus(a, R, kB, gamma, s, outer);
    EXPECT_NEAR(m.lambda, std::sqrt(kB / (2 * gamma)), 1e-12);
    EXPECT_NEAR(m.height(a), 0.0, 1e-12);
    EXPECT_NEAR(m.slope(a), s, 1e-12);
    const double d = 1e-2;
    EXPECT_NEAR(m.slope(a + 1.0), (m.height(a + 1 + d) - m.height(a + 1 - d)) / (2 * d), 1e-6);
    if (outer == MongeAnnulus::Outer::clamped) {
      EXPECT_NEAR(m.height(R), 0.0, 1e-10);
      EXPECT_NEAR(m.slope(R), 0.0, 1e-12);
    } else {
      EXPECT_EQ(m.c[1], 0.0);  // zero vertical shear
      EXPECT_NEAR(laplacian(m, R - 2 * d, d), 0.0, 1e-6);  // zero moment (to O(d))
    }
    // The equation lap (lap - 1/lambda^2) h = 0 at an interior point.
    // Nested central differences: truncation O((q/lambda)^2), round-off eps h/q^4.
    const double r = 30.0, q = 0.2;
    const double l4 = laplacian(m, r + q, q), l0 = laplacian(m, r, q), l_ = laplacian(m, r - q, q);
    const double lap_lap = (l4 - 2 * l0 + l_) / (q * q) + (l4 - l_) / (2 * q) / r;
    EXPECT_NEAR(lap_lap, l0 / (m.lambda * m.lambda), 2e-3 * std::abs(l0) / (m.lambda * m.lambda));
  }
}

TEST(PiezoMonge, FarRimGivesTheInfiniteMembraneK0Profile) {
  // R >> lambda: u(r) = -tan(phi) lambda K0(r/lambda) / K1(a/lambda); the footprint solves
  // K0(r/lambda) = 0.1 K0(a/lambda).
  const double a = 11, kB = 30, gamma = 1.0, s = -std::tan(5 * pi / 180);
  const MongeAnnulus m = solve_monge_annulus(a, 200.0, kB, gamma, s, MongeAnnulus::Outer::roller);
  const double l = m.lambda;
  const double ua = -s * l * std::cyl_bessel_k(0.0, a / l) / std::cyl_bessel_k(1.0, a / l);
  EXPECT_NEAR(m.height(a) - m.height(200.0), ua, 1e-9 * ua);
  double lo = a, hi = 200;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (std::cyl_bessel_k(0.0, mid / l) > 0.1 * std::cyl_bessel_k(0.0, a / l) ? lo : hi) = mid;
  }
  EXPECT_NEAR(monge_footprint_radius(m, 0.1), lo, 1e-8);
  // Footprints against tension (the paper's trend): smaller at higher gamma.
  double previous = 1e9;
  for (double g : {0.01, 0.05, 0.1, 1.0}) {
    const double fp = monge_footprint_radius(
        solve_monge_annulus(a, 200.0, kB, g, s, MongeAnnulus::Outer::roller), 0.1);
    EXPECT_LT(fp, previous) << g;
    previous = fp;
  }
}

double measure(const output::StepRecord& r, const std::string& name) {
  for (const auto& [n, v] : r.measures)
    if (n == name) return v;
  ADD_FAILURE() << "no measure " << name;
  return 0.0;
}

/// The Piezo1 case file with overrides, run quietly into a fresh directory.
RunResult run_piezo(const std::vector<std::string>& overrides, const std::string& name) {
  const LoadedCase lc = load_case(
      (std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / "piezo_footprint.toml").string(),
      overrides);
  RunSettings rs;
  rs.out_dir = test::fresh_dir("piezo", name);
  rs.quiet = true;
  return run_case(lc, rs, Log());
}

/// The fast steep-rim set-up (gamma = 0.1 pN/nm, R = 50 nm, edge 4 -> 10 nm, 750 dofs, the
/// augmented rim with penalty 10, no output files) followed by `extra` overrides.
std::vector<std::string> fast_steep_rim(const std::vector<std::string>& extra) {
  std::vector<std::string> o = {"constraints.tension=0.1", "mesh.outer=50.0",
                                "mesh.edge_length=4.0", "mesh.edge_length_outer=10.0",
                                "boundary.0.penalty=10.0",
                                "boundary.0.enforcement=\"augmented\"", "output.formats=[]"};
  o.insert(o.end(), extra.begin(), extra.end());
  return o;
}

TEST(PiezoFootprintCase, SmallSlopeMatchesMongeAndShrinksWithTension) {
  // The case file at phi = 5 degrees on a coarse graded mesh (465 vertices, R = 100 nm,
  // edge 3 -> 16 nm) and two tensions by continuation; the Monge solution has the same four
  // conditions. Measured: u(a) 0.5 % below Monge (mostly the previous-step shear
  // stabilisation, mu = 2 gamma: 1.0 % at mu = 1, 0.45 % at mu = 0.12), footprint within
  // 0.1 % (with the case file's rim penalty 10, CLI: -0.50 % / -0.42 % and
  // -0.01 % / -0.05 % at gamma = 0.1 / 0.05).
  const double a = 11, R = 100, kB = 30, phi = 5;
  const RunResult r = run_piezo({"mesh.outer=100.0", "mesh.edge_length=3.0", "mesh.edge_length_outer=16.0",
                                  "boundary.0.angle_deg=5.0", "continuation.parameter=\"constraints.tension\"",
                                  "continuation.values=[0.1, 0.05]"},
                                 "small_slope");
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.summary.steps.size(), 2u);
  double previous_footprint = 0.0;
  for (const auto& step : r.summary.steps) {
    const double gamma = step.parameter;
    SCOPED_TRACE("gamma = " + std::to_string(gamma));
    const MongeAnnulus m = solve_monge_annulus(a, R, kB, gamma, -std::tan(phi * pi / 180),
                                               MongeAnnulus::Outer::roller);
    // The dome edge is held at z = 0: u(a) = -z_outer.
    const double u_rim = -measure(step, "z_outer"), u_monge = m.height(a) - m.height(R);
    EXPECT_NEAR(u_rim, u_monge, 0.01 * u_monge);
    record_validation("Piezo 5°: dome-edge height u(a) (nm), γ = " + std::to_string(gamma), u_monge,
                      "linear Monge", u_rim, "annulus 11..100 nm, 3 → 16 nm");
    const double fp = measure(step, "footprint"), fp_monge = monge_footprint_radius(m, 0.1);
    EXPECT_NEAR(fp, fp_monge, 0.01 * fp_monge);
    record_validation("Piezo 5°: footprint radius (nm), γ = " + std::to_string(gamma), fp_monge,
                      "linear Monge", fp, "annulus 11..100 nm, 3 → 16 nm");
    EXPECT_LT(measure(step, "rim_range"), 0.02);  // axisymmetric to the mesh's irregularity
    EXPECT_GT(fp, previous_footprint);            // lower tension, wider footprint
    previous_footprint = fp;
    std::cout << "gamma " << gamma << ": u(a) " << u_rim << " (Monge " << u_monge
              << "), footprint " << fp << " (Monge " << fp_monge << "), rim range "
              << measure(step, "rim_range") << ", m3 " << measure(step, "rim_m3") << "\n";
  }
}


TEST(PiezoFootprintCase, RegularRimsHalveTheMongeDeficitAndTheRimNoise) {
  // The small-slope set-up above at gamma = 0.1 with mesh.regular_rims: every rim vertex has
  // 3 faces, so the limit rim has no tangent kinks (docs/tutorials/piezo.md, "Regular
  // rims"). Measured with the default rim penalty: u(a) 0.7253 against Monge 0.7274 (-0.29 %;
  // default rims 0.7234, -0.55 %), footprint 33.156 (-0.01 %), rim_range 4.3e-4 (default rims
  // 1.3e-2); with the case file's penalty 10 (CLI): 0.7249 (-0.35 %), 33.169,
  // 4.0e-4.
  const double a = 11, R = 100, kB = 30, phi = 5, gamma = 0.1;
  const RunResult r = run_piezo({"mesh.outer=100.0", "mesh.edge_length=3.0", "mesh.edge_length_outer=16.0",
                                  "mesh.regular_rims=true", "boundary.0.angle_deg=5.0",
                                  "continuation.parameter=\"constraints.tension\"",
                                  "continuation.values=[0.1]"},
                                 "regular_rims");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  const auto& step = r.summary.steps.back();
  const MongeAnnulus m = solve_monge_annulus(a, R, kB, gamma, -std::tan(phi * pi / 180),
                                             MongeAnnulus::Outer::roller);
  const double u_rim = -measure(step, "z_outer"), u_monge = m.height(a) - m.height(R);
  EXPECT_NEAR(u_rim, u_monge, 0.004 * u_monge);  // default rims: 0.55 % off
  const double fp_monge = monge_footprint_radius(m, 0.1);
  EXPECT_NEAR(measure(step, "footprint"), fp_monge, 0.001 * fp_monge);
  EXPECT_LT(measure(step, "rim_range"), 2e-3);  // default rims: 1.3e-2
}

TEST(PiezoFootprintCase, SlopeRampReachesSeventyDegrees) {
  const RunResult r = run_piezo({"constraints.tension=1.0", "mesh.outer=30.0", "mesh.edge_length=2.5",
                                  "mesh.edge_length_outer=6.0", "boundary.0.penalty=100.0",
                                  "continuation.values=[20.0, 45.0, 70.0]", "output.formats=[]"},
                                 "seventy");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 3u);
  const auto m = [](const output::StepRecord& st, const std::string& n) { return test::measure(st, n); };
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& st = r.summary.steps[i];
    EXPECT_LE(st.newton_iterations, 40) << "step " << i;  // measured 12, 12, 27
    ASSERT_TRUE(st.negative_eigenvalues.has_value());
    EXPECT_EQ(*st.negative_eigenvalues, 0) << "the axisymmetric state is stable";
    // Mesh noise on this coarse rim: measured 2.7e-3 .. 4.3e-3 (1e-5 on the 1.5 nm rim).
    EXPECT_LT(m(st, "rim_m3"), 1e-2) << "no three-fold deformation of a circular rim";
    if (i > 0) {
      const auto& prev = r.summary.steps[i - 1];
      // u(a) = -z_outer grows with the slope; the footprint narrows (measured on the finer
      // mesh: 18.82 -> 17.69 nm from 20 to 70 degrees).
      EXPECT_GT(-m(st, "z_outer"), -m(prev, "z_outer") + 0.5);
      EXPECT_LT(m(st, "footprint"), m(prev, "footprint"));
    }
  }
}

TEST(PiezoFootprintCase, AugmentedRimReachesSeventyDegreesAtLowTension) {
  // gamma = 0.1 pN/nm (lambda = 12.2 nm), the slope ramped 25 -> 50 -> 70 degrees with the
  // augmented-Lagrangian rim (penalty 10 pN/nm^2, 17x softer than the default here; the
  // multipliers per rim edge make the slope exact in the edge mean) and the `initial` shear
  // reference with mu = 2 gamma (docs/tutorials/piezo.md, "Results"). With the plain
  // penalty 100 the tangent is indefinite in most iterations on the R = 60 nm, edge 3 -> 8
  // mesh (52 Newton iterations at 30 degrees, 30 of them at a relative residual of 2.4e-5
  // with a diagonal shift of 50-76), and a plain soft penalty imposes the slope loosely;
  // this coarse mesh (R = 50 nm, edge 4 -> 10 nm, 750 dofs) keeps the test fast. Without
  // the augmented rim the test fails (the keys and the rim_* measures do not exist).
  const RunResult r = run_piezo(
      fast_steep_rim({"material.stabilisation.reference=\"initial\"",
                      "material.stabilisation.mu=0.2", "continuation.values=[25.0, 50.0, 70.0]"}),
      "augmented_seventy");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 3u);
  const auto m = [](const output::StepRecord& st, const std::string& n) { return test::measure(st, n); };
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& st = r.summary.steps[i];
    SCOPED_TRACE("step " + std::to_string(i));
    // The Uzawa updates met the slope and the position in every edge mean.
    EXPECT_LE(m(st, "rim_slope_error"), 1e-4);
    EXPECT_LE(m(st, "rim_position_error"), 1e-4 * 10.0);
    EXPECT_GE(m(st, "rim_multiplier_updates"), 1.0);
    // The pointwise mismatch keeps the limit surface's interpolation error (measured 3-4e-2
    // on this mesh): the reason the multipliers act per edge.
    EXPECT_GT(m(st, "rim_slope_error_pointwise"), 10 * m(st, "rim_slope_error"));
    ASSERT_TRUE(st.negative_eigenvalues.has_value());
    EXPECT_EQ(*st.negative_eigenvalues, 0);
    EXPECT_LT(m(st, "rim_m3"), 2e-2);  // measured 5.8e-3 .. 8.9e-3 (mesh level)
    if (i > 0) {
      const auto& prev = r.summary.steps[i - 1];
      EXPECT_GT(-m(st, "z_outer"), -m(prev, "z_outer") + 1.0);  // measured 3.57, 6.81, 9.06
      EXPECT_LT(m(st, "footprint"), m(prev, "footprint"));     // 32.10, 30.96, 29.63 nm
      // The multiplier (the edge-mean part of the reaction moment per unit rim length)
      // grows with the slope.
      EXPECT_GT(m(st, "rim_slope_multiplier_max"), m(prev, "rim_slope_multiplier_max"));
    }
  }
  // 70 degrees: u(a) within 1 % of the finer, larger annulus (R = 60 nm, edge 3 -> 8 nm, the
  // same rim condition: 9.126 nm; measured here 9.057).
  EXPECT_NEAR(-m(r.summary.steps[2], "z_outer"), 9.126, 0.01 * 9.126);
}


TEST(PiezoFootprintCase, StiffPositionPenaltyMeetsTheRimInFewerUzawaUpdates) {
  // The augmented rim with a soft penalty (10 pN/nm: the slope's k h² must stay soft to keep
  // the tangent definite) holds the position softly too, and its multipliers
  // converge slowly (contraction ~0.99 per update on the larger meshes: 30 updates, 88-107
  // Newton iterations per step on the R = 60 nm mesh). boundary.0.position_penalty = 1000
  // stiffens the position alone. Measured on this fast mesh (default previous-step
  // reference, 25 -> 50 -> 70 degrees): updates 2/7/5 -> 2/2/2, the edge-mean position
  // error 6.4-6.6e-4 -> 1.5-4.8e-5 nm, u(a) at 70 degrees 9.740 -> 9.695 nm (-0.46 %; on the
  // R = 60 nm, edge 3 mesh -0.14 %, with 3 x less run time). Fails if the key is ignored
  // (the position error stays at the soft penalty's).
  auto run = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> o = extra;
    o.push_back("continuation.values=[25.0, 50.0, 70.0]");
    const RunResult r = run_piezo(fast_steep_rim(o), name);
    EXPECT_TRUE(r.converged) << r.summary.reason;
    return r;
  };
  const RunResult soft = run({}, "position_soft");
  const RunResult stiff = run({"boundary.0.position_penalty=1000.0"}, "position_stiff");
  ASSERT_EQ(soft.summary.steps.size(), 3u);
  ASSERT_EQ(stiff.summary.steps.size(), 3u);
  double soft_updates = 0.0, stiff_updates = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    SCOPED_TRACE("step " + std::to_string(i));
    const auto& a = soft.summary.steps[i];
    const auto& b = stiff.summary.steps[i];
    soft_updates += test::measure(a, "rim_multiplier_updates");
    stiff_updates += test::measure(b, "rim_multiplier_updates");
    EXPECT_LE(test::measure(b, "rim_slope_error"), 1e-4);
    EXPECT_LT(test::measure(b, "rim_position_error"), 1e-4);
    EXPECT_GT(test::measure(a, "rim_position_error"), 5.0 * test::measure(b, "rim_position_error"));
    ASSERT_TRUE(b.negative_eigenvalues.has_value());
    EXPECT_EQ(*b.negative_eigenvalues, 0);
  }
  EXPECT_LT(stiff_updates, soft_updates);
  const double u_soft = -test::measure(soft.summary.steps[2], "z_outer");
  const double u_stiff = -test::measure(stiff.summary.steps[2], "z_outer");
  EXPECT_NEAR(u_stiff / u_soft, 1.0, 0.008);
}

TEST(PiezoFootprintCase, CaseFileRepeatsSeventyDegreesToTheConvergedPasses) {
  // The case file's own ramp (plain penalty 10 rim, previous-step stabilisation with one pass
  // per step, values 25, 50, 70, 70, 70: docs/tutorials/piezo.md, "Results") on the fast
  // mesh. With one pass the last step's size biases the answer (the term resists the step's
  // in-plane motion); the repeated 70-degree steps are passes at the final angle and must
  // reach what 8 passes per step give. Measured: u(a) 9.378 -> 9.723 -> 9.754 nm against
  // 9.765 with 8 passes (the first 70-degree step is 4 % low, the last 0.11 %).
  const std::vector<std::string> mesh = {"constraints.tension=0.1", "mesh.outer=50.0",
                                         "mesh.edge_length=4.0", "mesh.edge_length_outer=10.0",
                                         "output.formats=[]"};
  const RunResult r = run_piezo(mesh, "case_ramp");
  std::vector<std::string> passes = mesh;
  passes.insert(passes.end(), {"material.stabilisation.passes=8", "continuation.values=[25.0, 50.0, 70.0]"});
  const RunResult p = run_piezo(passes, "case_ramp_passes");
  ASSERT_TRUE(r.converged) << r.summary.reason;
  ASSERT_TRUE(p.converged) << p.summary.reason;
  ASSERT_EQ(r.summary.steps.size(), 5u);
  ASSERT_EQ(p.summary.steps.size(), 3u);
  for (const auto& st : r.summary.steps) {
    ASSERT_TRUE(st.negative_eigenvalues.has_value());
    EXPECT_EQ(*st.negative_eigenvalues, 0) << "step " << st.step;
  }
  const auto u = [](const output::StepRecord& st) { return -test::measure(st, "z_outer"); };
  const double u_passes = u(p.summary.steps.back());
  const double first = u(r.summary.steps[2]), last = u(r.summary.steps[4]);
  EXPECT_LT(std::abs(last - u_passes), 0.05 * std::abs(first - u_passes));
  EXPECT_NEAR(last, u_passes, 0.003 * u_passes);
  EXPECT_NEAR(test::measure(r.summary.steps[4], "footprint"),
              test::measure(p.summary.steps.back(), "footprint"),
              0.003 * test::measure(p.summary.steps.back(), "footprint"));
}

TEST(PiezoFootprintCase, TangentialProjectionMakesSeventyDegreesIndependentOfMu) {
  // The in-plane stabilisation must change the converged shape little, and less
  // for smaller mu. The fast 70-degree set-up above, with the `initial` shear reference:
  // doubling mu (0.2 -> 0.4 pN/nm) lowers u(a) by 5.8 % when the term sees all motion
  // (9.055 -> 8.532 nm, E_b 15.83 -> 18.65 pN nm), and by 0.33 % when it sees only the
  // tangential motion (9.771 -> 9.739 nm, E_b 12.66 -> 12.81), whose mu -> 0 limit (9.80,
  // from mu = 0.1 ... 0.8: 9.786, 9.771, 9.739, 9.672) is also what the previous-step
  // reference gives with the projection (9.800). Fails without the projection (the key
  // does not exist) or if the projection let the term act on normal motion.
  auto u_rim = [&](const std::string& mu, const std::string& projection) {
    const RunResult r = run_piezo(
        fast_steep_rim({"material.stabilisation.reference=\"initial\"",
                        "continuation.values=[35.0, 70.0]", "material.stabilisation.mu=" + mu,
                        "material.stabilisation.projection=\"" + projection + "\""}),
        "projection_" + projection + "_" + mu);
    EXPECT_TRUE(r.converged) << r.summary.reason;
    if (r.summary.steps.size() != 2u) return 0.0;
    return -test::measure(r.summary.steps.back(), "z_outer");
  };
  const double t2 = u_rim("0.2", "tangential"), t4 = u_rim("0.4", "tangential");
  const double n2 = u_rim("0.2", "none"), n4 = u_rim("0.4", "none");
  std::cout << "u(a) at 70 degrees: tangential " << t2 << " / " << t4 << ", none " << n2
            << " / " << n4 << " (mu 0.2 / 0.4)\n";
  EXPECT_LT(std::abs(t2 - t4), 0.006 * t2) << "projected: mu barely matters";
  EXPECT_GT(n2 - n4, 0.04 * n2) << "unprojected: the bias the projection removes";
  EXPECT_GT(t2, n2) << "the unprojected term resists the normal motion";
  EXPECT_NEAR(t2, 9.80, 0.01 * 9.80) << "the mu -> 0 limit";
}

TEST(PiezoFootprintCase, DefaultStabilisationBiasAtSeventyDegreesIsSmallAndShrinksWithMu) {
  // The hardest open case: the default previous-step reference (one pass) on the
  // fast 70-degree set-up, mu = 0.1, 0.2 (the case's 2 gamma), 0.4 pN/nm. Measured u(a)
  // 9.764, 9.740, 9.665 nm (and 9.463 at 0.8): the change per doubling of mu shrinks with
  // mu (0.075 -> 0.024 nm), and at 2 gamma the answer is 0.25 % from mu = 0.1.
  std::vector<double> u;
  for (const char* mu : {"0.1", "0.2", "0.4"}) {
    const RunResult r = run_piezo(fast_steep_rim({"continuation.values=[25.0, 50.0, 70.0]",
                                                  std::string("material.stabilisation.mu=") + mu}),
                                  std::string("default_mu_") + mu);
    ASSERT_TRUE(r.converged) << "mu " << mu << ": " << r.summary.reason;
    ASSERT_EQ(r.summary.steps.size(), 3u);
    u.push_back(-test::measure(r.summary.steps.back(), "z_outer"));
  }
  std::cout << "u(a) at 70 degrees, previous-step reference: " << u[0] << ", " << u[1] << ", "
            << u[2] << " (mu 0.1, 0.2, 0.4)\n";
  EXPECT_GT(u[0], u[1]);
  EXPECT_GT(u[1], u[2]);
  EXPECT_GT(u[1] - u[2], 2.0 * (u[0] - u[1])) << "shrinks faster than linearly with mu";
  EXPECT_LT(u[0] - u[1], 0.005 * u[0]) << "small at the case value";
}


TEST(PiezoFootprintCase, ResumedAugmentedRunContinuesWithTheRimMultipliers) {
  // Checkpoint version 4 keeps the augmented rim's multipliers: a run interrupted after the
  // first slope step and resumed takes the same second step as the uninterrupted run. With
  // the multipliers restarted at 0 (version 3) the second step needs more Uzawa updates and
  // ends elsewhere in the tolerance band.
  const std::vector<std::string> o =
      fast_steep_rim({"boundary.0.tolerance=1e-5", "continuation.values=[20.0, 30.0]"});
  const LoadedCase lc = load_case(
      (std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / "piezo_footprint.toml").string(), o);
  RunSettings full;
  full.out_dir = test::fresh_dir("piezo", "resume_full");
  full.quiet = true;
  full.threads = 1;
  const RunResult ref = run_case(lc, full, Log());
  ASSERT_TRUE(ref.converged) << ref.summary.reason;
  ASSERT_EQ(ref.summary.steps.size(), 2u);

  RunSettings part = full;
  part.out_dir = test::fresh_dir("piezo", "resume_part");
  part.max_steps = 1;
  EXPECT_FALSE(run_case(lc, part, Log()).converged);
  const Checkpoint cp = read_checkpoint(part.out_dir / kCheckpointFile);
  ASSERT_EQ(cp.next_step, 1u);
  ASSERT_FALSE(cp.rim_multipliers.empty());
  double largest = 0.0;
  for (double v : cp.rim_multipliers) largest = std::max(largest, std::abs(v));
  EXPECT_GT(largest, 0.0) << "the stored multipliers are the converged, nonzero ones";

  RunSettings again = part;
  again.max_steps = 0;
  again.resume = part.out_dir;
  const RunResult resumed = run_case(lc, again, Log());
  ASSERT_TRUE(resumed.converged) << resumed.summary.reason;
  ASSERT_EQ(resumed.summary.steps.size(), 2u);
  const auto& a = resumed.summary.steps[1];
  const auto& b = ref.summary.steps[1];
  EXPECT_EQ(test::measure(a, "rim_multiplier_updates"), test::measure(b, "rim_multiplier_updates"));
  EXPECT_NEAR(test::measure(a, "z_outer"), test::measure(b, "z_outer"), 1e-9);
  EXPECT_NEAR(a.energy.total, b.energy.total, 1e-9 * std::abs(b.energy.total));
}

}  // namespace
}  // namespace memshell::scene
