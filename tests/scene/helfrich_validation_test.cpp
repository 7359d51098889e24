// Physics validation of the Helfrich vesicle solver through Scene + NewtonSolver:
// closed vesicles relaxing at fixed area and volume, Newton's convergence order,
// thread-count determinism of a real scene, the prolate branch at reduced volume 0.9, and
// the bias of the shear stabilisation. docs/tutorials/vesicles.md reports the numbers printed here.
//
// Conventions (docs/design.md): w = kB (H - H0)^2 with kB = 2 kappa, so the sphere's bending
// energy is 4 pi kB = 8 pi kappa; L = E + lambda_A (A - A0) + lambda_V (V - V0), so the
// tension is lambda_A and the pressure (inside - outside) is p = -lambda_V.
//
// Relaxation protocol (relax below), as memshell run solves these closed surfaces: the
// default in-plane scheme is the mesh gauge, one Newton solve. A case that asks for the
// stabilisation (update = "full") gets run_case's passes instead: one Newton solve with the
// stabilisation measured against the previous converged state, then re-reference and solve
// again until a pass starts in equilibrium of the unstabilised problem to sqrt(tolerance).
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "memshell/physics/term.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/mesh_gauge_for.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/newton.h"
#include "support/validation_record.h"

namespace memshell::scene {
namespace {

using physics::EnergyCategory;
constexpr double kPi = std::numbers::pi;
constexpr double kB = 20.0;  // pN nm (kB = 2 kappa)
constexpr double kR = 10.0;  // nm

std::string vesicle_case(int level, const std::string& scale, const std::string& extra) {
  return "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = " + std::to_string(level) +
         "\nscale = " + scale + "\n[material]\nkB = 20.0\n" + extra;
}

struct Built {
  LoadedCase loaded;
  mesh::TriangleMesh mesh;
  std::unique_ptr<Scene> scene;
};

Built build(const std::string& text) {
  Built b{load_case_from_string(text, "helfrich_validation.toml"), {}, nullptr};
  b.mesh = build_case_mesh(b.loaded.model, Log());
  b.scene =
      std::make_unique<Scene>(b.loaded.model, b.mesh, std::vector<Case>{b.loaded.model}, Log());
  return b;
}

struct Relaxed {
  bool converged = false;
  assembly::State state;
  solver::NewtonResult last;
  int iterations = 0;
  int passes = 0;
  double seconds = 0.0;
  double bending() const { return last.energy.category(EnergyCategory::bending); }
};

/// The scene's in-plane scheme, as memshell run applies it: one Newton solve with the mesh
/// gauge (the default on closed surfaces), or the stabilisation passes of the file comment.
Relaxed relax(Scene& scene, assembly::State s, solver::NewtonOptions o = {}, int max_passes = 40) {
  const auto t0 = std::chrono::steady_clock::now();
  o.compute_inertia = false;
  solver::NewtonSolver newton(scene.assembler(), o);
  Relaxed out;
  const auto gauge = make_mesh_gauge(scene);
  if (gauge) {
    newton.set_gauge(gauge.get());
    out.last = newton.solve(s);
    out.converged = out.last.converged();
    out.iterations = out.last.iterations;
    out.passes = 1;
    out.state = s;
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  for (int pass = 0; pass < max_passes; ++pass) {
    solver::NewtonResult r = newton.solve(s);
    if (!r.converged()) {
      out.last = std::move(r);
      out.state = s;
      return out;
    }
    out.iterations += r.iterations;
    out.passes = pass + 1;
    const double start = r.history.empty() ? 0.0 : r.history.front().relative_residual;
    out.last = std::move(r);
    scene.set_reference_configuration(s.x);
    if (scene.rereferences_state()) assembly::Assembler::rereference(s);
    if (pass > 0 && (out.last.iterations == 0 || start <= std::sqrt(o.tolerance))) {
      out.converged = true;
      break;
    }
  }
  out.state = s;
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

/// Relaxation with a decreasing stabilisation modulus: each mu of the schedule gets a
/// scene of its own (same mesh, same targets: the constraint targets are the initial
/// limit surface's), started from the previous state. A large mu makes Newton robust far
/// from equilibrium, a small one lets each pass move further; the physics (the
/// unstabilised equilibrium the passes converge to) is the same.
struct Schedule {
  std::vector<std::unique_ptr<Built>> scenes;
  Relaxed result;
  int iterations = 0, passes = 0;
  double seconds = 0.0;
};
Schedule relax_schedule(const std::string& text_without_stabilisation,
                        const std::vector<double>& mus, int passes_per_mu = 8,
                        solver::NewtonOptions o = {}) {
  Schedule out;
  assembly::State s;
  for (std::size_t i = 0; i < mus.size(); ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", mus[i]);
    auto b = std::make_unique<Built>(
        build(text_without_stabilisation + "\n[material.stabilisation]\nmu = " + buf + "\n"));
    if (i == 0) {
      s = b->scene->initial_state();
    } else {
      b->scene->set_reference_configuration(s.x);
      if (b->scene->rereferences_state()) assembly::Assembler::rereference(s);
    }
    const bool last = i + 1 == mus.size();
    out.result = relax(*b->scene, s, o, last ? 40 : passes_per_mu);
    out.iterations += out.result.iterations;
    out.passes += out.result.passes;
    out.seconds += out.result.seconds;
    if (out.result.passes == 0) return out;  // Newton failed
    s = out.result.state;
    out.scenes.push_back(std::move(b));
  }
  return out;
}

double reduced_volume(double A, double V) { return 6.0 * std::sqrt(kPi) * V / std::pow(A, 1.5); }

/// Principal moments of inertia of the limit surface (as a thin shell of unit density).
Eigen::Vector3d inertia_moments(Scene& scene, const Eigen::MatrixX3d& x) {
  const auto lm = scene.surface_at(x).limit_mesh(1);
  const auto& m = lm.mesh;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0.0;
  std::vector<std::pair<Eigen::Vector3d, double>> tri;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto& fv = m.faces[mesh::FaceId(static_cast<std::int32_t>(f))];
    const Eigen::Vector3d a = m.positions[fv[0]], b = m.positions[fv[1]], d = m.positions[fv[2]];
    const double w = 0.5 * (b - a).cross(d - a).norm();
    tri.emplace_back((a + b + d) / 3.0, w);
    c += w * (a + b + d) / 3.0;
    area += w;
  }
  c /= area;
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (const auto& [p, w] : tri) {
    const Eigen::Vector3d r = p - c;
    J += w * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();
}

/// Second moments (gyration) of the limit surface: principal extents.
Eigen::Vector3d gyration_extents(Scene& scene, const Eigen::MatrixX3d& x) {
  const auto lm = scene.surface_at(x).limit_mesh(1);
  const auto& m = lm.mesh;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < m.vertex_count(); ++i) c += m.positions[m.vertex(i)];
  c /= static_cast<double>(m.vertex_count());
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const Eigen::Vector3d r = m.positions[m.vertex(i)] - c;
    G += r * r.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(G).eigenvalues().cwiseSqrt();
}

/// Radius spread (max - min distance from the area centroid) / mean, over the limit mesh.
double asphericity(Scene& scene, const Eigen::MatrixX3d& x) {
  const auto lm = scene.surface_at(x).limit_mesh(1);
  const auto& m = lm.mesh;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (std::size_t f = 0; f < m.face_count(); ++f) {
    const auto& fv = m.faces[mesh::FaceId(static_cast<std::int32_t>(f))];
    const Eigen::Vector3d a = m.positions[fv[0]], b = m.positions[fv[1]], d = m.positions[fv[2]];
    const double w = 0.5 * (b - a).cross(d - a).norm();
    c += w * (a + b + d) / 3.0;
    area += w;
  }
  c /= area;
  double lo = 1e300, hi = 0.0, mean = 0.0;
  for (std::size_t i = 0; i < m.vertex_count(); ++i) {
    const double r = (m.positions[m.vertex(i)] - c).norm();
    lo = std::min(lo, r), hi = std::max(hi, r), mean += r;
  }
  mean /= static_cast<double>(m.vertex_count());
  return (hi - lo) / mean;
}

const std::string kPressureCase =
    "[constraints]\narea = \"global\"\npressure = 0.02\n";  // p = 0.02 pN/nm^2

// 1. An ellipsoid (1 x 1 x 1.1) at fixed area under a pressure p relaxes to the sphere:
//    bending energy 4 pi kB up to the discretisation error of the sphere itself at this
//    level, and the tension (area multiplier) obeys the Laplace law of the Helfrich sphere.
//    Derivation: on a sphere of radius R, L(R) = 4 pi kB (1 - H0 R)^2 + lambda (4 pi R^2 - A0)
//    - p 4/3 pi R^3; dL/dR = 0 gives lambda = p R / 2 + kB H0 (1 - H0 R) / R, so with
//    H0 = 0 the Laplace law lambda = p R / 2.
//    Why not fixed area AND fixed volume at v = 1: on the sphere the two constraint
//    gradients are parallel (the sphere maximises V at given A), the bordered system is
//    singular and only 2 lambda_A + R lambda_V is determined; Newton stalls there
//    (measured: relative residual 5e-4 after 12 iterations, level 2). docs/tutorials/vesicles.md.
TEST(HelfrichValidation, EllipsoidRelaxesToSphereWithLaplaceTension) {
  Built bs = build(vesicle_case(2, "[1.0, 1.0, 1.0]", kPressureCase));
  Built be = build(vesicle_case(2, "[1.0, 1.0, 1.1]", kPressureCase));
  const Relaxed sph = relax(*bs.scene, bs.scene->initial_state());
  const Relaxed ell = relax(*be.scene, be.scene->initial_state());
  ASSERT_TRUE(sph.converged) << solver::to_string(sph.last.status);
  ASSERT_TRUE(ell.converged) << solver::to_string(ell.last.status);
  const double e_ref = 4 * kPi * kB;
  const double e_sph = sph.bending(), e_ell = ell.bending();
  Scene& scene = *be.scene;
  const double A = ell.last.constraint_values[0];
  const double R = std::sqrt(A / (4 * kPi));
  const double tension = ell.state.multipliers[0];
  const double a0 = asphericity(scene, scene.initial_state().x);
  const double a1 = asphericity(scene, ell.state.x);
  std::printf(
      "sphere: E/4pikB = %.7f (%d passes, %d its, %.1f s); ellipsoid: E/4pikB = %.7f "
      "(%d passes, %d its, %.1f s), asphericity %.4f -> %.5f, tension %.6f, pR/2 %.6f\n",
      e_sph / e_ref, sph.passes, sph.iterations, sph.seconds, e_ell / e_ref, ell.passes,
      ell.iterations, ell.seconds, a0, a1, tension, 0.02 * R / 2);
  const double err_sph = std::abs(e_sph - e_ref);
  EXPECT_LT(std::abs(e_ell - e_ref), 2.0 * err_sph + 1e-5 * e_ref);
  record_validation("relaxed ellipsoid: bending energy / 4π kB", 1.0, "sphere, exact",
                    e_ell / e_ref, "icosphere level 2, 480 dofs");
  EXPECT_LT(a1, 0.1 * a0);  // the 10 % elongation is gone
  EXPECT_NEAR(tension, 0.02 * R / 2, 0.02 * (0.02 * R / 2));
  record_validation("relaxed ellipsoid: tension (pN/nm)", 0.02 * R / 2, "Laplace pR/2",
                    tension, "icosphere level 2, 480 dofs");
}

// 1b. The same Laplace law with a spontaneous curvature: H0 = 0.05 /nm on the sphere of
//     R = 10 nm (H0 R = 1/2) gives E = 4 pi kB (1 - H0 R)^2 = 0.25 x 4 pi kB and
//     lambda = p R / 2 + kB H0 (1 - H0 R) / R = 0.1 + 0.05 = 0.15 pN/nm: the H0 part is a
//     third of the tension, so a wrong sign or factor in the H0 terms fails the test.
//     Measured (level 2, the mesh gauge): E / 4 pi kB = 0.2502073 (exact 0.2500615 for the
//     discrete area), lambda = 0.150000 (predicted 0.1500000).
TEST(HelfrichValidation, SphereWithSpontaneousCurvatureObeysLaplaceLaw) {
  Built b = build(vesicle_case(2, "[1.0, 1.0, 1.0]", "H0 = 0.05\n" + kPressureCase));
  const Relaxed sph = relax(*b.scene, b.scene->initial_state());
  ASSERT_TRUE(sph.converged) << solver::to_string(sph.last.status);
  const double H0 = 0.05, p = 0.02;
  const double R = std::sqrt(sph.last.constraint_values[0] / (4 * kPi));
  const double e_exact = 4 * kPi * kB * (1 - H0 * R) * (1 - H0 * R);
  const double lambda_exact = p * R / 2 + kB * H0 * (1 - H0 * R) / R;
  const double tension = sph.state.multipliers[0];
  std::printf("H0 = 0.05: E/4pikB = %.7f (exact %.7f), tension %.6f (Laplace %.6f), %d passes\n",
              sph.bending() / (4 * kPi * kB), e_exact / (4 * kPi * kB), tension,
              lambda_exact, sph.passes);
  // Level-2 discretisation error of the sphere: 2.3e-4 x 4 pi kB (test 1).
  EXPECT_NEAR(sph.bending(), e_exact, 1e-3 * 4 * kPi * kB);
  record_validation("sphere, H0 R = 1/2: bending energy / 4π kB",
                    e_exact / (4 * kPi * kB), "4π kB (1 − H0 R)²",
                    sph.bending() / (4 * kPi * kB), "icosphere level 2, 480 dofs");
  EXPECT_NEAR(tension, lambda_exact, 0.02 * lambda_exact);
  record_validation("sphere, H0 R = 1/2: tension (pN/nm)", lambda_exact,
                    "Laplace pR/2 + kB H0 (1 − H0 R)/R", tension, "icosphere level 2, 480 dofs");
}

// 2. Newton converges quadratically on a smooth real problem: the ellipsoid above, one
//    solve with the default in-plane scheme (the mesh gauge), and one with the stabilisation
//    against the start (update = "full", mu = 0.1 pN/nm). In the quadratic regime
//    rho_{k+1} <= C rho_k^2 for the relative residuals rho above round-off.
TEST(HelfrichValidation, NewtonConvergesQuadratically) {
  for (const std::string scheme :
       {std::string(), std::string("[material.stabilisation]\nmu = 0.1\n[solver]\nupdate = \"full\"\n")}) {
    SCOPED_TRACE(scheme.empty() ? "mesh gauge" : "stabilisation");
    Built b = build(vesicle_case(2, "[1.0, 1.0, 1.1]", kPressureCase + scheme));
    ASSERT_EQ(scheme.empty(), b.scene->update() == model::SolverSettings::Update::gauge);
    solver::NewtonOptions o;
    o.compute_inertia = false;
    solver::NewtonSolver newton(b.scene->assembler(), o);
    const auto gauge = make_mesh_gauge(*b.scene);
    if (gauge) newton.set_gauge(gauge.get());
    auto s = b.scene->initial_state();
    const auto r = newton.solve(s);
    ASSERT_TRUE(r.converged()) << r.message;
    EXPECT_LE(r.iterations, 15);
    int pairs = 0;
    double worst = 0.0;
    for (std::size_t k = 0; k + 1 < r.history.size(); ++k) {
      const double a = r.history[k].relative_residual, c = r.history[k + 1].relative_residual;
      std::printf("  it %d rho %.3e (step alpha %.3g, shift %.2e)\n", r.history[k].iteration, a,
                  r.history[k].step_length, r.history[k].shift);
      // Pre-asymptotic (large, or not contracting), or at the floor: below 1e-12 the last
      // step is limited by round-off and, with the gauge, by the -delta diagonal of its rows
      // (mesh_gauge.h; measured 2.3e-9 -> 9.8e-14).
      if (a > 3e-2 || c >= a || c < 1e-12) continue;
      ++pairs;
      worst = std::max(worst, c / (a * a));
    }
    std::printf("  it %d rho %.3e; quadratic pairs %d, max rho_k+1/rho_k^2 = %.3g\n",
                r.history.back().iteration, r.history.back().relative_residual, pairs, worst);
    EXPECT_GE(pairs, 2);
    // A linearly converging Newton (an inexact tangent, or a shift that lags) gives ratios of
    // 1e2 to 1e4 and more here; the printed lines above are the measured ones.
    EXPECT_LT(worst, 100.0);
  }
}

// 3. Bitwise identical assembly for 1 and 2 threads on a real scene (level 3: 1280 faces,
//    above the assembler's parallel threshold), at a perturbed state with multipliers.
TEST(HelfrichValidation, AssemblyIsBitwiseIdenticalAcrossThreadCounts) {
  Built b = build(vesicle_case(
      3, "[1.0, 1.0, 1.1]", "H0 = 0.03\n[constraints]\narea = \"global\"\nvolume = \"fixed\"\n"));
  const auto& A = b.scene->assembler();
  ASSERT_GE(A.surface_elements().size(), 1024u);
  auto s = b.scene->initial_state();
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (Eigen::Index i = 0; i < s.x.rows(); ++i)
    for (int k = 0; k < 3; ++k) s.x(i, k) += 0.05 * nd(rng);
  A.apply_fixed(s.x);
  s.multipliers << 0.37, -0.011;
  const int saved = omp_get_max_threads();
  omp_set_dynamic(0);
  auto v1 = A.make_values(), v2 = A.make_values();
  omp_set_num_threads(1);
  A.assemble(s, {true, true}, v1);
  omp_set_num_threads(2);
  A.assemble(s, {true, true}, v2);
  omp_set_num_threads(saved);
  auto same = [](const Eigen::MatrixXd& a, const Eigen::MatrixXd& c) {
    return a.size() == c.size() &&
           std::memcmp(a.data(), c.data(), sizeof(double) * static_cast<std::size_t>(a.size())) ==
               0;
  };
  EXPECT_EQ(std::memcmp(&v1.energy.total, &v2.energy.total, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(v1.energy.by_category.data(), v2.energy.by_category.data(),
                        sizeof(double) * v1.energy.by_category.size()),
            0);
  EXPECT_TRUE(same(v1.gradient, v2.gradient));
  EXPECT_TRUE(same(v1.hessian, v2.hessian));
  EXPECT_TRUE(same(v1.constraint_gradients, v2.constraint_gradients));
  EXPECT_TRUE(same(v1.constraint_values, v2.constraint_values));
  EXPECT_GT(v1.gradient.norm(), 0.0);
}

// 4. Reduced volume v = 6 sqrt(pi) V / A^{3/2} = 0.9 at fixed area: from a prolate
//    spheroid (aspect 1.96, v ~ 0.9) the vesicle relaxes on the prolate branch.
//    Reference values in units of 8 pi kappa = 4 pi kB: the quasi-spherical (l = 2 mode)
//    estimate E/(8 pi kappa) = 1 + 3 (v^{-2/3} - 1) = 1.218 at v = 0.9 (excess bending
//    6 kappa dA/R_V^2 of the ellipsoidal mode, Helfrich's expansion), and the prolate
//    branch of Seifert, Berndl & Lipowsky, Phys. Rev. A 44, 1182 (1991), ~1.19 at v = 0.9
//    (read off their energy diagram; not checked against a table here). Measured: 1.1918 at
//    level 2 with the mesh gauge (docs/tutorials/vesicles.md), in 9 Newton iterations.
TEST(HelfrichValidation, ReducedVolume09RelaxesToProlate) {
  Built b = build(vesicle_case(2, "[1.0, 1.0, 1.96]",
                               "[constraints]\narea = \"global\"\nreduced_volume = 0.9\n"));
  const Relaxed r = relax(*b.scene, b.scene->initial_state());
  ASSERT_TRUE(r.converged) << "Newton failed: " << r.last.message;
  const double A = r.last.constraint_values[0], V = r.last.constraint_values[1];
  const double e = r.bending() / (4 * kPi * kB);
  const Eigen::Vector3d I = inertia_moments(*b.scene, r.state.x);  // ascending
  std::printf(
      "v = 0.9: E/4pikB = %.6f, v = %.8f, tension %.5f pN/nm, pressure %.5f pN/nm^2, "
      "inertia %.1f %.1f %.1f (%d its, %.1f s)\n",
      e, reduced_volume(A, V), r.state.multipliers[0], -r.state.multipliers[1], I[0], I[1], I[2],
      r.iterations, r.seconds);
  EXPECT_NEAR(reduced_volume(A, V), 0.9, 1e-6);
  EXPECT_GT(e, 1.15);
  EXPECT_LT(e, 1.218);                // below the quasi-spherical estimate
  EXPECT_NEAR(e, 1.19, 0.03 * 1.19);  // within 3 % of the prolate branch
  record_validation("prolate at v = 0.9: bending energy / 4π kB", 1.19,
                    "Seifert et al. 1991, read off", e, "icosphere level 2, 480 dofs");
  EXPECT_GT(I[2] / I[0], 1.3);        // elongated
  EXPECT_LT(I[2] / I[1], 1.02);       // two equal large moments: prolate, not oblate
}

// 5. Bias of the shear stabilisation: one stabilised solve from a 1 % elongated ellipsoid
//    (area fixed, pressure p) with mu = 1, 0.1, 0.01 pN/nm against the start. The
//    stabilisation resists the in-plane strain of the relaxation, so the bending energy
//    sits above the unstabilised minimum by an amount O(mu); the relaxation passes of
//    run_case (tests 1 and 4) then remove it. Asserted: the bias shrinks monotonically and
//    at least linearly with mu (ratio 5..30 per decade; measured 7.7 between mu = 1 and
//    0.1), is ~1e-3 relative at mu = 0.1 and < 1e-3 at mu = 0.01. E* is the linear
//    extrapolation to mu = 0 (measured 1.00015 x 4 pi kB; the fully relaxed value of test 1
//    is 1.000225, so the bias at 0.01 is between 0.5e-4 and 1.2e-4).
//    The scene default mu = 1e-3 kB/h^2 (~0.003 pN/nm here) is not used: Newton stalls
//    there from this start (relative residual ~5e-4 after 12 iterations, reported).
TEST(HelfrichValidation, StabilisationBiasShrinksWithMu) {
  std::vector<double> energy;
  for (const char* mu : {"1.0", "0.1", "0.01"}) {
    Built b = build(vesicle_case(2, "[1.0, 1.0, 1.01]",
                                 kPressureCase + "[material.stabilisation]\nmu = " + mu +
                                     "\n[solver]\nupdate = \"full\"\n"));
    solver::NewtonOptions o;
    o.compute_inertia = false;
    solver::NewtonSolver newton(b.scene->assembler(), o);
    auto s = b.scene->initial_state();
    const auto r = newton.solve(s);
    ASSERT_TRUE(r.converged()) << "mu " << mu << ": " << r.message;
    energy.push_back(r.energy.category(EnergyCategory::bending));
  }
  // Linear in mu: E(mu) = E* + c mu, so E* ~ E(0.01) - (E(0.1) - E(0.01)) / 9.
  const double e_star = energy[2] - (energy[1] - energy[2]) / 9.0;
  std::vector<double> bias;
  for (double e : energy) bias.push_back((e - e_star) / e_star);
  std::printf(
      "stabilisation bias: E/4pikB = %.8f %.8f %.8f (mu = 1, 0.1, 0.01), E* = %.8f, "
      "relative bias %.3e %.3e %.3e\n",
      energy[0] / (4 * kPi * kB), energy[1] / (4 * kPi * kB), energy[2] / (4 * kPi * kB),
      e_star / (4 * kPi * kB), bias[0], bias[1], bias[2]);
  EXPECT_GT(bias[0], bias[1]);
  EXPECT_GT(bias[1], bias[2]);
  EXPECT_GT(bias[2], 0.0);
  EXPECT_GT(bias[0] / bias[1], 5.0);  // O(mu)
  EXPECT_LT(bias[0] / bias[1], 30.0);
  EXPECT_LT(bias[1], 2e-3);
  record_validation("stabilisation bias of one solve at μ = 0.1", 0.0, "unstabilised, extrapolated",
                    bias[1], "icosphere level 2, 480 dofs");
  EXPECT_LT(bias[2], 1e-3);
}

// ---------------------------------------------------------------------------------------
// Study driver for docs/tutorials/vesicles.md (disabled: run with --gtest_also_run_disabled_tests).
// Environment: LV level (2), SC mesh.scale ("[1.0, 1.0, 1.1]"), EXTRA TOML appended after
// "kB = 20.0" (default: area global + volume fixed), OWN=1 keeps the scene's own targets
// (otherwise area and volume of the level's sphere), SCHED=0.1,0.01 relaxes with that mu
// schedule (PPM passes per mu), RELAX=1 with the case's mu; otherwise one Newton solve
// with its history.
TEST(HelfrichValidation, DISABLED_Explore) {
  const char* lv = std::getenv("LV");
  const char* sc = std::getenv("SC");
  const int level = lv ? std::atoi(lv) : 2;
  const std::string scale = sc ? sc : "[1.0, 1.0, 1.1]";
  const char* ex = std::getenv("EXTRA");
  const std::string extra = ex ? ex : "[constraints]\narea = \"global\"\nvolume = \"fixed\"\n";
  Built sph = build(vesicle_case(level, "[1.0, 1.0, 1.0]", extra));
  Built b = build(vesicle_case(level, scale, extra));
  auto p = b.scene->current_parameters();
  if (!std::getenv("OWN")) {
    p["area_target"] = {sph.scene->initial_area()};
    p["volume_target"] = {sph.scene->initial_volume()};
  }
  b.scene->apply(p);
  std::printf("dofs %d  A0 %g sphereA %g V %g\n", b.scene->assembler().free_dof_count(),
              p["area_target"][0], sph.scene->initial_area(), sph.scene->initial_volume());
  solver::NewtonOptions o;
  o.max_iterations = 12;
  solver::NewtonSolver newton(b.scene->assembler(), o);
  auto s = b.scene->initial_state();
  const auto t0 = std::chrono::steady_clock::now();
  if (std::getenv("SCHED")) {
    std::vector<double> mus;
    for (const char* q = std::getenv("SCHED"); *q;) {
      char* e;
      mus.push_back(std::strtod(q, &e));
      q = *e ? e + 1 : e;
    }
    Schedule sc = relax_schedule(vesicle_case(level, scale, extra), mus,
                                 std::getenv("PPM") ? std::atoi(std::getenv("PPM")) : 8);
    const auto& rr = sc.result;
    std::printf("sched conv %d passes %d it %d %.2fs E/4pikB %.7f mult %g %g\n", rr.converged,
                sc.passes, sc.iterations, sc.seconds, rr.bending() / (4 * kPi * kB),
                rr.state.multipliers[0],
                rr.state.multipliers.size() > 1 ? rr.state.multipliers[1] : 0.0);
    if (sc.scenes.empty()) return;
    const auto g = gyration_extents(*sc.scenes.back()->scene, rr.state.x);
    std::printf("extents %g %g %g  A %g V %g\n", g[0], g[1], g[2], rr.last.constraint_values[0],
                rr.last.constraint_values.size() > 1 ? rr.last.constraint_values[1] : 0.0);
    for (const auto& h : rr.last.history)
      std::printf("  it %d rel %.3e\n", h.iteration, h.relative_residual);
    return;
  }
  if (std::getenv("RELAX")) {
    Relaxed rr = relax(*b.scene, s);
    std::printf("relax conv %d passes %d it %d %.2fs E/4pikB %.6f mult %g %g\n", rr.converged,
                rr.passes, rr.iterations, rr.seconds, rr.bending() / (4 * kPi * kB),
                rr.state.multipliers[0],
                rr.state.multipliers.size() > 1 ? rr.state.multipliers[1] : 0.0);
    const auto g = gyration_extents(*b.scene, rr.state.x);
    std::printf("extents %g %g %g  A %g V %g\n", g[0], g[1], g[2], rr.last.constraint_values[0],
                rr.last.constraint_values.size() > 1 ? rr.last.constraint_values[1] : 0.0);
    return;
  }
  auto r = newton.solve(s);
  std::printf("%s Eb/4pikB %.9f asph %.5f %.2fs\n", solver::to_string(r.status),
              r.energy.category(EnergyCategory::bending) / (4 * kPi * kB),
              asphericity(*b.scene, r.last_iterate.x),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  for (const auto& h : r.history)
    std::printf(
        "  it %d res %.3e rel %.3e E %.8f alpha %.3g step %.3g shift %.3g lin %.3fs trials %d\n",
        h.iteration, h.residual, h.relative_residual, h.energy, h.step_length, h.step_norm, h.shift,
        h.linear_seconds, h.line_search_trials);
  std::printf("mult %s\n",
              [&] {
                std::string t;
                for (int i = 0; i < r.last_iterate.multipliers.size(); ++i)
                  t += std::to_string(r.last_iterate.multipliers[i]) + " ";
                return t;
              }()
                  .c_str());
}

}  // namespace
}  // namespace memshell::scene
