// The mesh gauge (solver.update = "gauge"; assembly/mesh_gauge.h, docs/solver.md "The mesh
// gauge"): the rows' Jacobian and their multiplier-weighted Hessian against finite
// differences on a real control mesh; an ellipsoid relaxing to the sphere in a few Newton
// iterations with quadratic convergence and no stabilisation; an answer independent of the
// rows' scale; the exact constrained inertia.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "memshell/assembly/mesh_gauge.h"
#include "memshell/physics/term.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"
#include "memshell/solver/newton.h"
#include "scene/scene_from_text.h"

namespace memshell::scene {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kB = 20.0;  // pN nm (kB = 2 kappa)

std::string ellipsoid(int level) {
  return "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = " + std::to_string(level) +
         "\nscale = [1.15, 1.0, 0.9]\n[material]\nkB = 20.0\n[constraints]\narea = "
         "\"global\"\nvolume = \"fixed\"\n[solver]\nupdate = \"gauge\"\n";
}

struct Built : testing::SceneFromText {
  explicit Built(const std::string& text) : SceneFromText(text, "mesh_gauge.toml") {}
};

TEST(MeshGauge, GaugesEveryControlPointOfAClosedSurfaceWithoutAStabilisation) {
  Built b(ellipsoid(1));
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), b.scene->assembler(),
                            b.scene->initial_state().x, assembly::GaugeWeights::uniform);
  EXPECT_EQ(gauge.gauged_count(), b.scene->assembler().control_count());
  EXPECT_EQ(gauge.rows(), 2 * gauge.gauged_count());
  EXPECT_EQ(b.scene->stabilisation_modulus(), 0.0);
  for (const auto& t : b.scene->assembler().terms())
    EXPECT_NE(t.term->category(), physics::EnergyCategory::stabilisation) << t.term->name();
}

std::string clamped_disk() {
  return "[mesh]\ngenerator = \"disk\"\nradius = 10.0\nedge_length = 2.5\n[material]\nkB = "
         "20.0\n[constraints]\ntension = 0.1\n[[boundary]]\nloop = \"outer\"\ncondition = "
         "\"clamped\"\n[solver]\nupdate = \"gauge\"\n";
}

// An open patch: the interior points get two rows, the rim and the ghost layer's edge one
// (loop spacing), held points none.
TEST(MeshGauge, GaugesTheRimAlongItsLoopOnAnOpenPatch) {
  Built b(clamped_disk());
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), b.scene->assembler(),
                            b.scene->initial_state().x, assembly::GaugeWeights::reference);
  EXPECT_GT(gauge.rows(), gauge.gauged_count());      // some points have one row
  EXPECT_LT(gauge.rows(), 2 * gauge.gauged_count());  // most have two
  Eigen::VectorXd eta, c;
  gauge.set_frames(b.scene->initial_state().x, eta);
  gauge.evaluate(b.scene->initial_state().x, 1.0, c, nullptr, nullptr, nullptr);
  EXPECT_LT(c.cwiseAbs().maxCoeff(), 1e-12);  // the start is in gauge
}

// J = dc/du and sum_r eta_r d2c_r/du2 against central differences of c and of J^T eta, on
// the closed ellipsoid and on the open patch (loop rows).
class MeshGaugeDerivatives : public ::testing::TestWithParam<int> {};

TEST_P(MeshGaugeDerivatives, JacobianAndWeightedHessianMatchFiniteDifferences) {
  Built b(GetParam() == 0 ? ellipsoid(1) : clamped_disk());
  const assembly::Assembler& a = b.scene->assembler();
  // Reference weights: every derivative path sees non-equal weights.
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), a, b.scene->initial_state().x,
                            assembly::GaugeWeights::reference);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  Eigen::MatrixX3d x = b.scene->initial_state().x;
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (int c = 0; c < 3; ++c) x(i, c) += u(rng);
  a.apply_fixed(x);
  Eigen::VectorXd eta;
  gauge.set_frames(x, eta);
  for (int r = 0; r < eta.size(); ++r) eta[r] = u(rng);
  const double kappa = 2.5;
  const int n = a.free_dof_count();

  Eigen::VectorXd c, jac, hess = Eigen::VectorXd::Zero(a.pattern().nonzeros());
  gauge.evaluate(x, kappa, c, &jac, &eta, &hess);
  auto jt_eta = [&](const Eigen::MatrixX3d& xs) {
    Eigen::VectorXd cs, js;
    gauge.evaluate(xs, kappa, cs, &js, nullptr, nullptr);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(n);
    gauge.add_transpose_product(js, eta, r);
    return r;
  };
  const double h = 1e-6;
  double worst_j = 0.0, worst_h = 0.0;
  const double jscale = jac.cwiseAbs().maxCoeff(), hscale = hess.cwiseAbs().maxCoeff();
  for (int f = 0; f < n; f += 5) {  // every 5th free dof: all kinds of fan positions
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[f] = 1.0;
    Eigen::MatrixX3d xp = x, xm = x;
    a.add_to_free(e, h, xp);
    a.add_to_free(e, -h, xm);
    Eigen::VectorXd cp, cm;
    gauge.evaluate(xp, kappa, cp, nullptr, nullptr, nullptr);
    gauge.evaluate(xm, kappa, cm, nullptr, nullptr, nullptr);
    // Column f of J: J^T e_r for every row r is the f-th entry of J^T applied to unit rows.
    Eigen::VectorXd column(gauge.rows());
    for (int r = 0; r < gauge.rows(); ++r) {
      Eigen::VectorXd unit = Eigen::VectorXd::Zero(gauge.rows());
      unit[r] = 1.0;
      Eigen::VectorXd jr = Eigen::VectorXd::Zero(n);
      gauge.add_transpose_product(jac, unit, jr);
      column[r] = jr[f];
    }
    worst_j = std::max(worst_j, ((cp - cm) / (2 * h) - column).cwiseAbs().maxCoeff() / jscale);
    // Column f of the weighted Hessian (upper-triangular pattern: entry (min, max)).
    const Eigen::VectorXd fd = (jt_eta(xp) - jt_eta(xm)) / (2 * h);
    for (int g = 0; g < n; ++g) {
      const int slot = a.pattern().find(std::min(f, g), std::max(f, g));
      const double exact = slot >= 0 ? hess[slot] : 0.0;
      worst_h = std::max(worst_h, std::abs(fd[g] - exact) / hscale);
    }
  }
  EXPECT_LT(worst_j, 1e-8);
  EXPECT_LT(worst_h, 1e-7);
}

INSTANTIATE_TEST_SUITE_P(ClosedAndOpen, MeshGaugeDerivatives, ::testing::Values(0, 1));

// With the start's mean value weights the start itself is in gauge (what keeps an open
// graded patch graded).
TEST(MeshGauge, TheStartSatisfiesTheGaugeOfItsOwnWeights) {
  Built b(ellipsoid(2));
  const Eigen::MatrixX3d x = b.scene->initial_state().x;
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), b.scene->assembler(), x,
                            assembly::GaugeWeights::reference);
  Eigen::VectorXd eta, c;
  gauge.set_frames(x, eta);
  gauge.evaluate(x, 1.0, c, nullptr, nullptr, nullptr);
  EXPECT_LT(c.cwiseAbs().maxCoeff(), 1e-12);
  assembly::MeshGauge equal(b.scene->surface().control_mesh(), b.scene->assembler(), x,
                            assembly::GaugeWeights::uniform);
  equal.set_frames(x, eta);
  equal.evaluate(x, 1.0, c, nullptr, nullptr, nullptr);
  EXPECT_GT(c.cwiseAbs().maxCoeff(), 1e-2);  // the stretched icosphere is not evenly spread
}

struct Relaxed {
  solver::NewtonResult result;
  assembly::State state;
  double bending() const { return result.energy.category(physics::EnergyCategory::bending); }
};

Relaxed relax(Scene& scene, double gauge_scale = 0.0) {
  assembly::MeshGauge gauge(scene.surface().control_mesh(), scene.assembler(),
                            scene.initial_state().x, assembly::GaugeWeights::uniform);
  solver::NewtonOptions o;
  o.gauge_scale = gauge_scale;
  o.max_iterations = 40;
  solver::NewtonSolver newton(scene.assembler(), o);
  newton.set_gauge(&gauge);
  Relaxed out{{}, scene.initial_state()};
  out.result = newton.solve(out.state);
  return out;
}

// The 1.15 x 1 x 0.9 ellipsoid at fixed area and volume (level 2): Newton converges in a
// few iterations, quadratically at the end, to a near-sphere whose bending energy is within
// the reduced volume's (v < 1) few percent above 4 pi kB.
TEST(MeshGauge, EllipsoidRelaxesInAFewQuadraticNewtonIterations) {
  Built b(ellipsoid(2));
  const Relaxed r = relax(*b.scene);
  ASSERT_TRUE(r.result.converged()) << r.result.message;
  EXPECT_LE(r.result.iterations, 12);
  const auto& h = r.result.history;
  ASSERT_GE(h.size(), 3u);
  // Quadratic: the last reduction is at least the square of the one before (with slack).
  const double q1 = h[h.size() - 2].relative_residual, q2 = h.back().relative_residual;
  EXPECT_LT(q2, 100.0 * q1 * q1) << q1 << " -> " << q2;
  EXPECT_GT(r.bending(), 4 * kPi * kB);
  EXPECT_LT(r.bending(), 1.05 * 4 * kPi * kB);
  EXPECT_EQ(r.result.inertia.negative, 0);  // a stable minimum on the gauge manifold
  // Every control point at the tangential centroid of its neighbours.
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), b.scene->assembler(),
                            b.scene->initial_state().x, assembly::GaugeWeights::uniform);
  Eigen::VectorXd eta, c;
  gauge.set_frames(r.state.x, eta);
  gauge.evaluate(r.state.x, 1.0, c, nullptr, nullptr, nullptr);
  EXPECT_LT(c.cwiseAbs().maxCoeff(), 1e-9);  // nm (k times the tangential offset)
}

// The eigenpairs on the gauge manifold at the relaxed ellipsoid: as many negative as the
// inertia says (none), ascending, the modes in the manifold's tangent space; the full
// Hessian's smallest eigenvalue, with its tangential directions, is negative there.
TEST(MeshGauge, EigenpairsOnTheGaugeManifoldAgreeWithTheInertia) {
  Built b(ellipsoid(2));
  assembly::MeshGauge gauge(b.scene->surface().control_mesh(), b.scene->assembler(),
                            b.scene->initial_state().x, assembly::GaugeWeights::uniform);
  solver::NewtonSolver newton(b.scene->assembler());
  newton.set_gauge(&gauge);
  assembly::State state = b.scene->initial_state();
  const solver::NewtonResult r = newton.solve(state);
  ASSERT_TRUE(r.converged()) << r.message;
  ASSERT_EQ(r.inertia.negative, 0);
  const StateStability s = analyse_gauged_state(b.scene->assembler(), gauge, newton.gauge_scale(),
                                                state, 1.0, r.inertia.negative, 3);
  ASSERT_TRUE(s.pairs.ok) << s.pairs.failure;
  ASSERT_EQ(s.pairs.values.size(), 3);
  EXPECT_GT(s.pairs.values[0], 0.0);
  EXPECT_LE(s.pairs.values[0], s.pairs.values[1]);
  EXPECT_LE(s.pairs.values[1], s.pairs.values[2]);
  const StateStability full = analyse_state(b.scene->assembler(), state, 1.0, -1, 1);
  ASSERT_TRUE(full.pairs.ok) << full.pairs.failure;
  EXPECT_LT(full.pairs.values[0], s.pairs.values[0]);  // tangential directions included
}

// The torus R = 2, r = 1 (24 x 12) at fixed area relaxes to the Clifford torus, whose
// Willmore energy is 2 pi^2 (Willmore's conjecture, Marques & Neves 2014): E = 2 pi^2 kB,
// here within the 24 x 12 mesh's discretisation error (measured 4.6e-4).
TEST(MeshGauge, TorusRelaxesToTheCliffordTorusEnergy) {
  Built b("[mesh]\ngenerator = \"torus\"\nR = 2.0\nr = 1.0\nn_major = 24\nn_minor = 12\n"
          "[material]\nkB = 20.0\n[constraints]\narea = \"global\"\n[solver]\nupdate = "
          "\"gauge\"\n");
  const Relaxed r = relax(*b.scene);
  ASSERT_TRUE(r.result.converged()) << r.result.message;
  EXPECT_LE(r.result.iterations, 15);
  const double clifford = 2 * kPi * kPi * kB;
  EXPECT_GT(r.bending(), clifford);  // the torus minimises W among tori
  EXPECT_LT(r.bending() / clifford - 1.0, 1e-3);
  EXPECT_EQ(r.result.inertia.negative, 0);
}

// The rows' scale kappa conditions the system only: scaled by 100 it gives the same
// equilibrium to round-off (1e-10 relative in the energy).
TEST(MeshGauge, TheEquilibriumDoesNotDependOnTheRowScale) {
  Built b(ellipsoid(2));
  const Relaxed r1 = relax(*b.scene, 0.05);
  const Relaxed r2 = relax(*b.scene, 5.0);
  ASSERT_TRUE(r1.result.converged() && r2.result.converged());
  EXPECT_NEAR(r1.bending(), r2.bending(), 1e-10 * r1.bending());
  EXPECT_LT((r1.state.x - r2.state.x).cwiseAbs().maxCoeff(), 1e-7);  // nm on a 10 nm vesicle
  EXPECT_NEAR(r1.state.multipliers[0], r2.state.multipliers[0],
              1e-7 * std::abs(r1.state.multipliers[0]));
}

}  // namespace
}  // namespace memshell::scene

namespace memshell::scene {
namespace {

// solver.update = "auto": the gauge on closed surfaces without local area under load
// stepping, the stabilisation elsewhere; "full" (the default) and "gauge" are kept as given.
TEST(MeshGauge, AutoPicksTheGaugeOnClosedSurfacesUnderLoadStepping) {
  using U = model::SolverSettings::Update;
  const std::string sphere =
      "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 1\n[material]\nkB = 20.0\n";
  const std::string automatic = "[solver]\nupdate = \"auto\"\n";
  auto update = [](const std::string& text) { return Built(text).scene->update(); };
  EXPECT_EQ(update(sphere + "[constraints]\narea = \"global\"\n" + automatic), U::gauge);
  // "auto" is the default.
  EXPECT_EQ(update(sphere + "[constraints]\narea = \"global\"\n"), U::gauge);
  EXPECT_EQ(update(sphere + "[constraints]\narea = \"global\"\n[solver]\nupdate = \"full\"\n"),
            U::full);
  EXPECT_EQ(update(sphere + "[constraints]\narea = \"local\"\n" + automatic), U::full);
  EXPECT_EQ(update(sphere +
                   "[constraints]\narea = \"global\"\npressure = 0.0\n[continuation]\n"
                   "parameter = \"constraints.pressure\"\nstart = 0.0\nstop = -0.1\nmethod = \"arc_length\"\n" +
                   automatic),
            U::full);
  std::string disk = clamped_disk();
  disk.erase(disk.find("[solver]"));
  EXPECT_EQ(update(disk + automatic), U::full);
  // With the gauge the scene carries no stabilisation term.
  EXPECT_EQ(Built(sphere + "[constraints]\narea = \"global\"\n" + automatic)
                .scene->stabilisation_modulus(),
            0.0);
}

}  // namespace
}  // namespace memshell::scene
