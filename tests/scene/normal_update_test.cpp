// Normal-only Newton updates on closed surfaces (solver.update = "normal"; scene/
// normal_subspace.h, docs/solver.md "Normal-only updates on closed surfaces"): an ellipsoid
// relaxing to the sphere at fixed area under a pressure, against the exact sphere and the
// full update; convergence inside a pass and the number of passes; the rigid-body anchors;
// the refusals.
//
// Conventions (docs/design.md): w = kB H^2 with kB = 2 kappa, the sphere's bending energy is
// 4 pi kB; L = E + lambda_A (A - A0) - p V, so the Laplace law of the Helfrich sphere with
// H0 = 0 is lambda_A = p R / 2 (tests/scene/helfrich_validation_test.cpp, test 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <Eigen/Dense>

#include "memshell/core/error.h"
#include "memshell/physics/term.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/normal_subspace.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/newton.h"
#include "scene/scene_from_text.h"

namespace memshell::scene {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kB = 20.0;  // pN nm (kB = 2 kappa)

std::string vesicle(const std::string& scale, const std::string& mu) {
  return "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = " + scale +
         "\n[material]\nkB = 20.0\n[material.stabilisation]\nmu = " + mu +
         "\n[constraints]\narea = \"global\"\npressure = 0.02\n";
}

struct Built : testing::SceneFromText {
  explicit Built(const std::string& text) : SceneFromText(text, "normal_update.toml") {}
};

/// (max - min) / mean distance of the limit points at the vertices from their least-squares
/// sphere's centre (not their centroid: the normal update translates the shape freely, and
/// the vertex distribution is not uniform).
double asphericity(Scene& scene, const Eigen::MatrixX3d& x) {
  const Eigen::MatrixX3d p = scene.surface_at(x).limit_positions();
  // |p - c|^2 = r^2  <=>  2 p . c + (r^2 - |c|^2) = |p|^2, linear in (c, r^2 - |c|^2).
  Eigen::MatrixXd a(p.rows(), 4);
  a << 2 * p, Eigen::VectorXd::Ones(p.rows());
  const Eigen::VectorXd b = p.rowwise().squaredNorm();
  const Eigen::Vector4d sol = a.colPivHouseholderQr().solve(b);
  const Eigen::RowVector3d c = sol.head<3>().transpose();
  const Eigen::VectorXd r = (p.rowwise() - c).rowwise().norm();
  return (r.maxCoeff() - r.minCoeff()) / r.mean();
}

struct NormalRun {
  solver::NewtonResult result;
  assembly::State state;
  double bending() const { return result.energy.category(physics::EnergyCategory::bending); }
};

NormalRun relax_normal(Scene& scene, NormalSource source) {
  solver::NewtonSolver newton(scene.assembler());
  newton.set_subspace(make_normal_update(scene, source, 50, "normal_update.toml", 0, Log()));
  NormalRun out{{}, scene.initial_state()};
  out.result = newton.solve(out.state);
  return out;
}

// The ellipsoid (1 x 1 x 1.1, level 2, mu = 0: no stabilisation at all) relaxes to the
// sphere with the normal update. Tolerance on the energy, and why: the normal update keeps
// the tangential distribution of the control points, so its error is that of the round
// sphere on this mesh's parametrisation -- the error of evaluating the interpolated
// icosphere (no relaxation, 1.65e-2 at level 2, docs/performance.md, "Error against run time"), not the much
// smaller error of the full update with its tangential relaxation (2.3e-4): the assertion is
// 0 < E/4pikB - 1 < 1.1 x that evaluation error, computed here.
TEST(NormalUpdate, EllipsoidRelaxesToSphereWithLaplaceTensionInFewPasses) {
  Built ell(vesicle("[1.0, 1.0, 1.1]", "0.0"));
  Built sph(vesicle("[1.0, 1.0, 1.0]", "0.0"));
  auto values = sph.scene->assembler().make_values();
  sph.scene->assembler().assemble_energy(sph.scene->initial_state(), values);
  const double e_ref = 4 * kPi * kB;
  const double eval_error = values.energy.category(physics::EnergyCategory::bending) / e_ref - 1;

  const NormalRun r = relax_normal(*ell.scene, NormalSource::limit);
  ASSERT_TRUE(r.result.converged()) << r.result.message;
  const double err = r.bending() / e_ref - 1;
  const double R = std::sqrt(r.result.constraint_values[0] / (4 * kPi));
  const double tension = r.state.multipliers[0];
  const double a0 = asphericity(*ell.scene, ell.scene->initial_state().x);
  const double a1 = asphericity(*ell.scene, r.state.x);
  std::printf("normal update: E/4pikB - 1 = %.4e (icosphere evaluated: %.4e), %d passes, %d "
              "iterations, asphericity %.4f -> %.5f, tension %.6f (pR/2 %.6f), reduced residual "
              "%.2e, full %.2e pN\n",
              err, eval_error, r.result.passes, r.result.iterations, a0, a1, tension,
              0.02 * R / 2, r.result.residual, r.result.full_residual);
  EXPECT_GT(err, 0.0);
  EXPECT_LT(err, 1.1 * eval_error);
  EXPECT_LT(a1, 0.1 * a0);
  // The tension dE/dA carries the same O(h) parametrisation error as the energy, larger:
  // measured 3.8e-2, 1.4e-2, 6.3e-3 at levels 2, 3, 4 (the full update: within 2e-2).
  EXPECT_NEAR(tension, 0.02 * R / 2, 0.05 * (0.02 * R / 2));
  EXPECT_LE(r.result.passes, 6);
  EXPECT_EQ(r.result.inertia.negative, 0);

  // Quadratic convergence inside every pass: rho_{k+1} <= C rho_k^2 for the relative
  // residuals above round-off (a pass restarts at iteration 0 with new normals).
  int pairs = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < r.result.history.size(); ++k) {
    const auto &a = r.result.history[k], &b = r.result.history[k + 1];
    if (b.iteration == 0 || a.relative_residual > 1e-2 || b.relative_residual < 1e-13) continue;
    ++pairs;
    worst = std::max(worst, b.relative_residual / (a.relative_residual * a.relative_residual));
  }
  std::printf("  quadratic pairs %d, max rho_k+1 / rho_k^2 = %.3g\n", pairs, worst);
  EXPECT_GE(pairs, 2);
  EXPECT_LT(worst, 100.0);
}

// The two normal sources converge to the same equilibrium up to the O(h^2) difference of
// the directions' tangential parts (a different subspace per pass, the same fixed point up
// to the tangential freedom the passes leave).
TEST(NormalUpdate, LimitAndControlNormalsAgree) {
  Built a(vesicle("[1.0, 1.0, 1.1]", "0.0")), b(vesicle("[1.0, 1.0, 1.1]", "0.0"));
  const NormalRun la = relax_normal(*a.scene, NormalSource::limit);
  const NormalRun cb = relax_normal(*b.scene, NormalSource::control);
  ASSERT_TRUE(la.result.converged()) << la.result.message;
  ASSERT_TRUE(cb.result.converged()) << cb.result.message;
  std::printf("limit normals: E = %.10f (%d passes, %d its); control: E = %.10f (%d, %d)\n",
              la.bending(), la.result.passes, la.result.iterations, cb.bending(),
              cb.result.passes, cb.result.iterations);
  EXPECT_NEAR(la.bending(), cb.bending(), 1e-3 * la.bending());
}

// Rigid-body anchors: the held points (the scene's fully fixed control point and the
// anchors) pin the three translations -- their normals span R^3 well (smallest singular
// value of the held normals far from 0) -- and no more points are held than that.
TEST(NormalUpdate, AnchorsPinTheThreeTranslations) {
  for (const std::string scale : {"[1.0, 1.0, 1.0]", "[1.0, 1.0, 1.5]"}) {
    Built b(vesicle(scale, "0.0"));
    solver::ReducedBasis basis(b.scene->assembler());
    const Eigen::MatrixX3d x = b.scene->initial_state().x;
    const Eigen::MatrixX3d n = control_mesh_normals(b.scene->surface().control_mesh(), x);
    const std::vector<int> anchors = set_normal_directions(x, n, basis);
    Eigen::MatrixXd held(0, 3);
    for (Eigen::Index c = 0; c < x.rows(); ++c) {
      const int j = basis.column_of(static_cast<int>(c));
      if (j >= 0 && !basis.held(j)) continue;
      held.conservativeResize(held.rows() + 1, 3);
      held.row(held.rows() - 1) = n.row(c);
    }
    const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(held).singularValues();
    std::printf("%s: %d anchors, %d held points, singular values of their normals %.3f %.3f "
                "%.3f\n",
                scale.c_str(), static_cast<int>(anchors.size()), static_cast<int>(held.rows()),
                sv[0], sv[1], sv[2]);
    EXPECT_EQ(held.rows(), 3) << scale;
    EXPECT_GT(sv[2], 0.5) << scale;
  }
}

TEST(NormalUpdate, RefusedOnOpenSurfacesAndWithLocalArea) {
  Built disk("[mesh]\ngenerator = \"disk\"\nradius = 20.0\nedge_length = 5.0\n[material]\nkB = "
             "20.0\n[[boundary]]\nloop = 0\ncondition = \"clamped\"\n");
  try {
    make_normal_update(*disk.scene, NormalSource::limit, 50, "disk.toml", 7, Log());
    FAIL() << "no error on an open surface";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("closed surface"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("solver.update"), std::string::npos) << e.what();
  }
  Built local("[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 1\n[material]\nkB = "
              "20.0\n[constraints]\narea = \"local\"\nvolume = \"fixed\"\n");
  EXPECT_THROW(make_normal_update(*local.scene, NormalSource::limit, 50, "l.toml", 0, Log()),
               InputError);
  EXPECT_THROW(load_case_from_string(vesicle("[1.0, 1.0, 1.0]", "0.0") +
                                         "[solver]\nupdate = \"tangent\"\n",
                                     "bad.toml"),
               InputError);
}

}  // namespace
}  // namespace memshell::scene
