// The shift search of KktSolver over a sequence of Newton-like systems: every accepted step
// comes from a positive definite reduced Hessian, and the search costs at most two
// factorisations per step on average.

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/kkt_solver.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::shifted_laplacian;
using testing::to_sparse;

/// Smallest eigenvalue of Z^T A Z, Z an orthonormal basis of null(C^T).
double reduced_min_eigenvalue(const Eigen::MatrixXd& a, const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(c.cols());
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(c).householderQ();
  const Eigen::MatrixXd z = q.rightCols(n - m);
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(z.transpose() * a * z).eigenvalues()[0];
}

struct Sequence {
  int solves = 0;
  int factorizations = 0;
  int shifted = 0;
};

/// Solves with K_k = tridiag(-1, 2, -1) - sigma_k I for sigma_k from sigma0 down to 0 (a
/// Newton run approaching a minimum), checking every accepted step.
Sequence run(const Eigen::MatrixXd& c, double sigma0, int steps) {
  const int n = static_cast<int>(c.rows());
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(n, sigma0), p, v);
  KktSolver solver(p);
  Sequence out;
  for (int k = 0; k < steps; ++k) {
    const double sigma = sigma0 * std::pow(0.7, k) * (k + 1 < steps);
    const Eigen::MatrixXd a = shifted_laplacian(n, sigma);
    to_sparse(a, p, v);
    const KktSolution s = solver.solve(v, c, Eigen::VectorXd::LinSpaced(n, 1.0, -1.0),
                                       Eigen::VectorXd::Zero(c.cols()), KktOptions{});
    EXPECT_TRUE(s.ok) << s.failure << " at sigma " << sigma;
    if (!s.ok) return out;
    const Eigen::MatrixXd shifted = a + s.shift * Eigen::MatrixXd::Identity(n, n);
    EXPECT_GT(reduced_min_eigenvalue(shifted, c), 0.0) << "sigma " << sigma;
    EXPECT_LT((c.transpose() * s.dx).norm(), 1e-10);
    ++out.solves;
    out.factorizations += s.factorizations;
    out.shifted += s.shift > 0.0;
  }
  // The last system has a positive definite K: the exact step.
  return out;
}

TEST(KktShiftSearch, AtMostTwoFactorisationsPerStepWhenShiftsAreNeeded) {
  // A generic constraint leaves the lowest modes in the tangent space, so while sigma is
  // above the reduced spectrum every step needs a shift.
  const int n = 40;
  const Eigen::MatrixXd c = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  const Sequence s = run(c, 0.3, 25);
  ASSERT_EQ(s.solves, 25);
  EXPECT_GT(s.shifted, 5);
  const double average = static_cast<double>(s.factorizations) / s.solves;
  std::printf("  %d solves, %d shifted, %.2f factorisations per solve\n", s.solves, s.shifted,
              average);
  EXPECT_LE(average, 2.0);
}

TEST(KktShiftSearch, IndefiniteHessianWithPositiveReducedHessianCostsOneFactorisation) {
  // The constraint pins the one negative mode of K (as an area constraint pins the mode
  // its tension destabilises): K is indefinite, the reduced Hessian positive definite, and
  // after the first step the LDL^T is the only factorisation.
  const int n = 40;
  const double sigma = 0.01;  // below lambda_2, above lambda_1 of tridiag(-1, 2, -1)
  const Eigen::MatrixXd k = shifted_laplacian(n, sigma);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(k);
  ASSERT_LT(eig.eigenvalues()[0], 0.0);
  ASSERT_GT(eig.eigenvalues()[1], 0.0);
  const Eigen::MatrixXd c = eig.eigenvectors().col(0);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  KktSolver solver(p);
  int factorizations = 0;
  const int steps = 10;
  for (int i = 0; i < steps; ++i) {
    const KktSolution s = solver.solve(v * (1.0 + 0.01 * i), c, Eigen::VectorXd::Ones(n),
                                       Eigen::VectorXd::Zero(1), KktOptions{});
    ASSERT_TRUE(s.ok) << s.failure;
    EXPECT_EQ(s.shift, 0.0);
    EXPECT_EQ(s.reduced_negative, 0);
    factorizations += s.factorizations;
  }
  EXPECT_LE(factorizations, steps + 1);  // the first step's failed LL^T, then one each
}

}  // namespace
}  // namespace memshell::solver
