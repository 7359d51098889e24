// The shape equations: exact Jacobians against finite differences (interior and at a pole,
// right-hand side and boundary rows), the cylinder of Derenyi's radius as an exact
// equilibrium, and a sphere solved from a perturbed guess with energy 4 pi kB.

#include "memshell/axisymmetric/shape_equations.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "memshell/axisymmetric/solve.h"
#include "memshell/core/error.h"

namespace memshell::axisymmetric {
namespace {

constexpr double kPi = std::numbers::pi;

Problem coated_annulus() {
  Problem p;
  p.kB = 20.0;
  p.kG = -7.0;
  p.tension = 0.1;
  p.pressure = 0.003;
  p.H0 = {0.01, 0.05, 400.0, 50.0};
  p.inner.kind = End::Kind::rim;
  p.inner.r = 3.0;
  p.inner.psi = 0.3;  // z free: axial force row
  p.inner.axial_force = 2.0;
  p.outer.kind = End::Kind::rim;
  p.outer.r = 40.0;
  p.outer.z = 0.0;  // psi free: moment row
  return p;
}

Eigen::VectorXd some_state(double r) {
  Eigen::VectorXd y(kStateSize);
  y << 0.4, r, 0.2, -0.3, 0.15, -0.05, 0.7, 0.02, 0.3, 0.1;
  return y;
}

double fd_rhs_error(const BvpSystem& sys, const Eigen::VectorXd& y, const Eigen::VectorXd& p,
                    Where w) {
  Eigen::VectorXd f, fpv, fmv;
  Eigen::MatrixXd fy, fp, a, b;
  sys.rhs(0.0, y, p, w, f, fy, fp);
  double worst = 0.0;
  for (int k = 0; k < kStateSize + 2; ++k) {
    const double h = 1e-6;
    Eigen::VectorXd yp = y, ym = y, pp = p, pm = p;
    if (k < kStateSize) {
      yp[k] += h;
      ym[k] -= h;
    } else {
      pp[k - kStateSize] += h;
      pm[k - kStateSize] -= h;
    }
    sys.rhs(0.0, yp, pp, w, fpv, a, b);
    sys.rhs(0.0, ym, pm, w, fmv, a, b);
    const Eigen::VectorXd col =
        k < kStateSize ? Eigen::VectorXd(fy.col(k)) : Eigen::VectorXd(fp.col(k - kStateSize));
    worst = std::max(worst, ((fpv - fmv) / (2 * h) - col).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

TEST(ShapeEquations, RhsJacobianMatchesFiniteDifferences) {
  for (Load load : {Load::pressure, Load::inner_force}) {
    const ScaledProblem sp = scale_problem(coated_annulus(), load);
    const BvpSystem sys = make_shape_system(sp);
    Eigen::VectorXd p(2);
    p << 3.7, 0.8;
    EXPECT_LT(fd_rhs_error(sys, some_state(0.9), p, Where::interior), 1e-7);
  }
  Problem cap = coated_annulus();
  cap.inner = End{};
  cap.inner.kind = End::Kind::pole;
  cap.inner.psi = 0.0;
  const ScaledProblem sp = scale_problem(cap, Load::pressure);
  const BvpSystem sys = make_shape_system(sp);
  Eigen::VectorXd y = some_state(0.0), p(2);
  y[kPsi] = 0.0;
  p << 3.7, 0.8;
  EXPECT_LT(fd_rhs_error(sys, y, p, Where::left_end), 1e-7);
}

TEST(ShapeEquations, BoundaryJacobianMatchesFiniteDifferences) {
  for (Load load : {Load::inner_force, Load::outer_height, Load::inner_angle}) {
    const ScaledProblem sp = scale_problem(coated_annulus(), load);
    const BvpSystem sys = make_shape_system(sp);
    const Eigen::VectorXd ya = some_state(0.3), yb = some_state(2.0);
    Eigen::VectorXd p(2);
    p << 3.7, 0.8;
    Eigen::VectorXd g, gp1, gm1;
    Eigen::MatrixXd ga, gb, gpm, A, B, C;
    sys.bc(ya, yb, p, g, ga, gb, gpm);
    ASSERT_EQ(g.size(), 11);
    double worst = 0.0;
    for (int k = 0; k < 2 * kStateSize + 2; ++k) {
      const double h = 1e-6;
      Eigen::VectorXd ap = ya, am = ya, bp = yb, bm = yb, pp = p, pm = p;
      Eigen::VectorXd col;
      if (k < kStateSize) {
        ap[k] += h;
        am[k] -= h;
        col = ga.col(k);
      } else if (k < 2 * kStateSize) {
        bp[k - kStateSize] += h;
        bm[k - kStateSize] -= h;
        col = gb.col(k - kStateSize);
      } else {
        pp[k - 2 * kStateSize] += h;
        pm[k - 2 * kStateSize] -= h;
        col = gpm.col(k - 2 * kStateSize);
      }
      sys.bc(ap, bp, pp, gp1, A, B, C);
      sys.bc(am, bm, pm, gm1, A, B, C);
      worst = std::max(worst, ((gp1 - gm1) / (2 * h) - col).lpNorm<Eigen::Infinity>());
    }
    EXPECT_LT(worst, 1e-7) << load_name(load);
  }
}

TEST(ShapeEquations, DerenyiCylinderIsAnExactEquilibrium) {
  // psi = -pi/2, r = R0, Q = -kB/(2 R0), lr = 0, lz = -sqrt(kB gamma): every rate but z, a,
  // Eb vanishes and Hm = 0 (scaled units, kB = 1, length sqrt(kB/gamma): R0 = 1/2).
  Problem p = coated_annulus();
  p.H0 = {};
  p.pressure = 0.0;
  const ScaledProblem sp = scale_problem(p, Load::pressure);
  const BvpSystem sys = make_shape_system(sp);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(kStateSize), prm(2), f;
  y[kPsi] = -kPi / 2;
  y[kR] = 0.5;
  y[kQ] = -1.0;
  y[kLz] = -1.0;  // -sqrt(kB gamma) in units of kB / length = sqrt(kB gamma)
  prm << 1.0, 0.0;
  Eigen::MatrixXd fy, fp;
  sys.rhs(0.0, y, prm, Where::interior, f, fy, fp);
  for (int k : {kPsi, kR, kQ, kLr, kLz, kEta}) EXPECT_NEAR(f[k], 0.0, 1e-15) << k;
  EXPECT_NEAR(hamiltonian(sp, y, 0.0), 0.0, 1e-15);
}

TEST(ShapeEquations, SphereHasBendingEnergyFourPiKB) {
  // A closed vesicle at tension gamma and pressure p = 2 gamma / R is the sphere of radius R
  // for any kB (the sphere is Willmore-critical); solved from a guess 20 % too large. The
  // tolerance bounds the residual of the cubic (O(h^3)); the mesh values are O(h^4) and far
  // more accurate, which the printed self-convergence shows.
  for (double tol : {1e-4, 1e-6, 1e-8}) {
    Problem p;
    p.kB = 20.0;
    p.tension = 0.1;
    p.pressure = 2.0 * 0.1 / 25.0;
    p.guess_radius = 30.0;
    p.inner.kind = End::Kind::pole;
    p.inner.psi = 0.0;
    p.inner.z = 0.0;
    p.outer.kind = End::Kind::pole;
    p.outer.psi = kPi;
    SolveOptions opt;
    opt.tolerance = tol;
    const Solution s = solve_axisymmetric(p, opt);
    ASSERT_TRUE(s.converged) << s.reason;
    EXPECT_NEAR(s.bending_energy / (4 * kPi * p.kB), 1.0, tol) << tol;
    EXPECT_NEAR(s.arc_length / (kPi * 25.0), 1.0, tol) << tol;
    EXPECT_NEAR(s.area / (4 * kPi * 625.0), 1.0, tol) << tol;
    EXPECT_LT(s.hamiltonian, tol);  // conserved exactly, discretely to the tolerance
    std::printf("sphere tol %.0e: Eb/(4 pi kB) - 1 = %.3e, L/(pi R) - 1 = %.3e, nodes %d\n", tol,
                s.bending_energy / (4 * kPi * p.kB) - 1.0, s.arc_length / (kPi * 25.0) - 1.0,
                s.nodes);
  }
}

TEST(ShapeEquations, SphereWithSpontaneousCurvature) {
  // E(R) = 4 pi kB (1 - H0 R)^2 + 4 pi gamma R^2 - 4/3 pi p R^3 is stationary at R when
  // p = 2 gamma / R - 2 kB H0 (1/R - H0) / R; the sphere of radius R must then solve the
  // shape equations, with bending energy 4 pi kB (1 - H0 R)^2 (a check of the H0 terms).
  const double kB = 20.0, gamma = 0.1, R = 25.0, H0 = 0.01;
  Problem p;
  p.kB = kB;
  p.tension = gamma;
  p.H0.H0 = H0;
  p.pressure = 2.0 * gamma / R - 2.0 * kB * H0 * (1.0 / R - H0) / R;
  p.guess_radius = 28.0;
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.0;
  p.inner.z = 0.0;
  p.outer.kind = End::Kind::pole;
  p.outer.psi = kPi;
  SolveOptions opt;
  opt.tolerance = 1e-7;
  const Solution s = solve_axisymmetric(p, opt);
  ASSERT_TRUE(s.converged) << s.reason;
  EXPECT_NEAR(s.arc_length / (kPi * R), 1.0, 1e-8);
  EXPECT_NEAR(s.bending_energy / (4 * kPi * kB * (1 - H0 * R) * (1 - H0 * R)), 1.0, 1e-8);
  EXPECT_NEAR(s.H.maxCoeff() * R, 1.0, 1e-7);
  EXPECT_NEAR(s.H.minCoeff() * R, 1.0, 1e-7);
}

TEST(ShapeEquations, FreeRimRadiusSettlesWhereTheRadialForceBalancesTheTension) {
  // A flat annulus whose outer rim is free in r and pulled outwards by a total radial force
  // F: the tension gives lr = gamma r, the natural condition lr(L) = F / (2 pi), so the rim
  // settles at r = F / (2 pi gamma), here 40 nm, from a guess at 30 nm.
  Problem p;
  p.kB = 20.0;
  p.tension = 0.1;
  p.inner.r = 5.0;
  p.inner.z = 0.0;
  p.inner.psi = 0.0;
  p.outer.guess_r = 30.0;  // r free
  p.outer.radial_force = 2.0 * kPi * 0.1 * 40.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  const Solution s = solve_axisymmetric(p);
  ASSERT_TRUE(s.converged) << s.reason;
  EXPECT_NEAR(s.r[s.nodes - 1], 40.0, 1e-9);
  EXPECT_NEAR(s.arc_length, 35.0, 1e-9);
  EXPECT_NEAR(s.area, kPi * (40.0 * 40.0 - 25.0), 1e-7);
  // Without a guess radius the free rim is refused, naming the key.
  Problem q = p;
  q.outer.guess_r = 0.0;
  try {
    validate_problem(q);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "outer.guess_r");
  }
}

TEST(ShapeEquations, InvalidProblemsNameTheKey) {
  Problem p = coated_annulus();
  p.kB = -1.0;
  try {
    validate_problem(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "kB");
  }
  p = coated_annulus();
  p.inner = End{};
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.5;
  try {
    validate_problem(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "inner.psi");
  }
  p.inner.psi = 0.0;
  p.outer.z.reset();  // no height anywhere: a free translation
  try {
    validate_problem(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "outer.z");
  }
  p.outer.z = 0.0;
  p.inner.z = 1.0;  // and outer.z = 0: a point force at the pole
  try {
    validate_problem(p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "inner.z");
  }
  // A load that cannot drive the problem.
  try {
    validate_load(coated_annulus(), Load::inner_height);  // inner.z is free there
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "inner.z");
  }
}

}  // namespace
}  // namespace memshell::axisymmetric
