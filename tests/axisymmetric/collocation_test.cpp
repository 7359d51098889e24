// The generic collocation solver on problems with exact solutions: the discrete Jacobian
// against finite differences, 4th-order convergence at the mesh points, and the adaptive
// refinement meeting its tolerance.

#include "memshell/axisymmetric/collocation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "memshell/axisymmetric/mesh_refinement.h"

namespace memshell::axisymmetric {
namespace {

// y'' = -p^2 y with y(0) = 0, y'(0) = 1, y(1) = sin(p_exact)/p_exact and p unknown: the
// solution y = sin(p t)/p, p = p_exact (nonlinear in the parameter).
BvpSystem oscillator(double p_exact) {
  BvpSystem sys;
  sys.n = 2;
  sys.n_params = 1;
  sys.rhs = [](double, const Eigen::VectorXd& y, const Eigen::VectorXd& p, Where,
               Eigen::VectorXd& f, Eigen::MatrixXd& fy, Eigen::MatrixXd& fp) {
    f.resize(2);
    f << y[1], -p[0] * p[0] * y[0];
    fy.resize(2, 2);
    fy << 0, 1, -p[0] * p[0], 0;
    fp.resize(2, 1);
    fp << 0, -2 * p[0] * y[0];
  };
  sys.bc = [p_exact](const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, const Eigen::VectorXd&,
                     Eigen::VectorXd& g, Eigen::MatrixXd& ga, Eigen::MatrixXd& gb,
                     Eigen::MatrixXd& gp) {
    g.resize(3);
    g << ya[0], ya[1] - 1.0, yb[0] - std::sin(p_exact) / p_exact;
    ga.setZero(3, 2);
    ga(0, 0) = 1;
    ga(1, 1) = 1;
    gb.setZero(3, 2);
    gb(2, 0) = 1;
    gp.setZero(3, 1);
  };
  return sys;
}

BvpSolution guess(int nodes) {
  BvpSolution s;
  s.t = Eigen::VectorXd::LinSpaced(nodes, 0.0, 1.0);
  s.Y.setZero(2, nodes);
  s.Y.row(0) = s.t.transpose();
  s.Y.row(1).setOnes();
  s.p = Eigen::VectorXd::Constant(1, 2.5);
  return s;
}

TEST(Collocation, JacobianMatchesFiniteDifferences) {
  const BvpSystem sys = oscillator(3.0);
  BvpSolution s = guess(7);
  s.Y.row(0) = (3.0 * s.t.array()).sin().matrix().transpose() * 0.4;
  Eigen::VectorXd R, Rp, Rm;
  Eigen::SparseMatrix<double> J;
  collocation_residual(sys, s, {}, R, &J);
  const Eigen::MatrixXd Jd(J);
  const Eigen::VectorXd x = flatten(s);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double h = 1e-6 * (1.0 + std::abs(x[k]));
    BvpSolution sp = s, sm = s;
    Eigen::VectorXd xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    unflatten(xp, sp);
    unflatten(xm, sm);
    collocation_residual(sys, sp, {}, Rp, nullptr);
    collocation_residual(sys, sm, {}, Rm, nullptr);
    worst = std::max(worst, ((Rp - Rm) / (2 * h) - Jd.col(k)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-7);
}

TEST(Collocation, FourthOrderAtTheMeshPoints) {
  // y = sin(p t)/p with p = 3 found as the parameter; error in p and y(1/2) ~ h^4.
  const BvpSystem sys = oscillator(3.0);
  double prev = 0.0;
  for (int nodes : {9, 17, 33}) {
    BvpSolution s = guess(nodes);
    const NewtonReport rep = newton_collocation(sys, {}, {}, s);
    ASSERT_TRUE(rep.converged);
    const double err =
        std::abs(s.p[0] - 3.0) + std::abs(s.Y(0, (nodes - 1) / 2) - std::sin(1.5) / 3.0);
    if (prev > 0.0) {
      const double order = std::log2(prev / err);
      EXPECT_GT(order, 3.8) << nodes;
      EXPECT_LT(order, 4.3) << nodes;
    }
    prev = err;
  }
}

TEST(Collocation, AdaptiveRefinementMeetsTheTolerance) {
  const BvpSystem sys = oscillator(3.0);
  for (double tol : {1e-4, 1e-6, 1e-8}) {
    BvpSolution s = guess(5);
    AdaptiveOptions opt;
    opt.tolerance = tol;
    const AdaptiveReport rep = solve_adaptive(sys, {}, opt, s);
    ASSERT_TRUE(rep.converged) << tol;
    EXPECT_LE(rep.max_error, tol);
    // The residual bounds the global error up to the problem's conditioning (order 1 here).
    EXPECT_LT(std::abs(s.p[0] - 3.0), 10 * tol) << tol;
  }
}

}  // namespace
}  // namespace memshell::axisymmetric
