// Symmetric indefinite sparse LDL^T (MUMPS): inertia and solves against dense Eigen on
// random symmetric matrices of prescribed inertia, shifts, 2x2 pivots, singular matrices.

#include <limits>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/sparse_ldlt.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::shifted_laplacian;
using testing::to_sparse;

/// Q diag(lambda) Q^T with Q a random orthogonal matrix: `negative` eigenvalues in
/// [-2, -0.1], `zero` exact zeros, the rest in [0.1, 2].
Eigen::MatrixXd random_symmetric(int n, int negative, int zero, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 2.0);
  std::normal_distribution<double> g;
  Eigen::VectorXd lambda(n);
  for (int i = 0; i < n; ++i) lambda[i] = i < negative ? -u(rng) : i < negative + zero ? 0.0 : u(rng);
  Eigen::MatrixXd x(n, n);
  for (int i = 0; i < n * n; ++i) x.data()[i] = g(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(x).householderQ();
  Eigen::MatrixXd a = q * lambda.asDiagonal() * q.transpose();
  return 0.5 * (a + a.transpose());
}

TEST(SparseLdlt, InertiaAndSolveOfRandomIndefiniteMatrices) {
  std::mt19937 rng(7);
  for (const auto& [n, negative] : {std::pair{12, 0}, {12, 5}, {30, 1}, {30, 29}, {60, 23}}) {
    const Eigen::MatrixXd a = random_symmetric(n, negative, 0, rng);
    assembly::SparsePattern p;
    Eigen::VectorXd v;
    to_sparse(a, p, v);
    SparseLdlt f(p);
    ASSERT_EQ(f.factorize(v), FactorStatus::ok) << "n " << n << " negative " << negative;
    EXPECT_EQ(f.inertia().negative, negative);
    EXPECT_EQ(f.inertia().zero, 0);
    EXPECT_EQ(f.inertia().positive, n - negative);
    Eigen::MatrixXd b(n, 3);
    for (int i = 0; i < b.size(); ++i) b.data()[i] = std::normal_distribution<double>()(rng);
    const Eigen::MatrixXd ref = a.fullPivLu().solve(b);
    EXPECT_LT((f.solve(b) - ref).norm(), 1e-10 * ref.norm());
  }
}

TEST(SparseLdlt, ShiftMovesTheInertiaAsTheSpectrum) {
  // tridiag(-1, 2, -1) - sigma I + tau I: the count of 2 - 2cos(k pi/(n+1)) < sigma - tau.
  const int n = 40;
  const double sigma = 1.3;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(n, sigma), p, v);
  SparseLdlt f(p);
  for (const double tau : {0.0, 0.2, 0.7, 1.31}) {
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(shifted_laplacian(n, sigma - tau));
    const int expected = static_cast<int>((eig.eigenvalues().array() < 0.0).count());
    ASSERT_EQ(f.factorize(v, tau), FactorStatus::ok) << "tau " << tau;
    EXPECT_EQ(f.inertia().negative, expected) << "tau " << tau;
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd ref = shifted_laplacian(n, sigma - tau).fullPivLu().solve(b);
    EXPECT_LT((f.solve(b) - ref).norm(), 1e-10 * ref.norm());
  }
  // The analysis is reused: refactorising with new values needs no new object.
  ASSERT_EQ(f.factorize(2.0 * v), FactorStatus::ok);
  EXPECT_GT(f.inertia().negative, 0);
}

TEST(SparseLdlt, ZeroDiagonalNeedsTwoByTwoPivots) {
  // [0 B; B^T 0] with B nonsingular has inertia (k, 0, k) and a zero diagonal, where an
  // LDL^T without pivoting stops at the first pivot.
  const int k = 8;
  Eigen::MatrixXd b = Eigen::MatrixXd::Identity(k, k);
  for (int i = 0; i + 1 < k; ++i) b(i, i + 1) = 0.5;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * k, 2 * k);
  a.topRightCorner(k, k) = b;
  a.bottomLeftCorner(k, k) = b.transpose();
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  SparseLdlt f(p);
  ASSERT_EQ(f.factorize(v), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, k);
  EXPECT_EQ(f.inertia().positive, k);
  const Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(2 * k, 1.0, 3.0);
  EXPECT_LT((a * f.solve(rhs) - rhs).norm(), 1e-12 * rhs.norm());
}

TEST(SparseLdlt, SingularMatrixIsReported) {
  std::mt19937 rng(11);
  const Eigen::MatrixXd a = random_symmetric(20, 4, 1, rng);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  SparseLdlt f(p);
  EXPECT_EQ(f.factorize(v), FactorStatus::singular);
  EXPECT_GE(f.inertia().zero, 1);
  // Shifted off the zero eigenvalue it is regular again: 4 eigenvalues <= -0.1 stay negative.
  ASSERT_EQ(f.factorize(v, 0.05), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, 4);
}

TEST(SparseLdlt, NonFiniteValuesFail) {
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(5, 0.0), p, v);
  v[2] = std::numeric_limits<double>::quiet_NaN();
  SparseLdlt f(p);
  EXPECT_EQ(f.factorize(v), FactorStatus::failed);
}

}  // namespace
}  // namespace memshell::solver
