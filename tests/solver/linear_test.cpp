// CHOLMOD wrapper and bordered (KKT) solver: solves against dense Eigen, not-PD
// detection, inertia of known indefinite matrices, constrained-Hessian inertia.

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/kkt_solver.h"
#include "memshell/solver/sparse_cholesky.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::shifted_laplacian;
using testing::to_sparse;

int analytic_negative_count(int n, double sigma) {
  int neg = 0;
  for (int k = 1; k <= n; ++k) neg += (2.0 - 2.0 * std::cos(k * M_PI / (n + 1)) - sigma) < 0.0;
  return neg;
}

TEST(SparseCholesky, SupernodalSolveMatchesDense) {
  const Eigen::MatrixXd a = shifted_laplacian(30, -0.5);  // SPD
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  SparseCholesky f(p, FactorMethod::supernodal_llt);
  ASSERT_EQ(f.factorize(v), FactorStatus::ok);
  Eigen::MatrixXd b = Eigen::MatrixXd::Random(30, 3);
  EXPECT_LT((f.solve(b) - a.ldlt().solve(b)).norm(), 1e-12 * b.norm());
  // Refactorisation with new values on the same symbolic analysis.
  ASSERT_EQ(f.factorize(2.0 * v), FactorStatus::ok);
  EXPECT_LT((f.solve(b) - (2.0 * a).ldlt().solve(b)).norm(), 1e-12 * b.norm());
  const Inertia in = f.inertia();
  EXPECT_EQ(in.positive, 30);
  EXPECT_EQ(in.negative, 0);
}

TEST(SparseCholesky, DetectsNotPositiveDefiniteAndShiftRepairsIt) {
  const Eigen::MatrixXd a = shifted_laplacian(21, 0.9);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  SparseCholesky f(p, FactorMethod::supernodal_llt);
  EXPECT_EQ(f.factorize(v), FactorStatus::not_positive_definite);
  EXPECT_LT(f.minor(), 21);
  // Smallest eigenvalue 2 - 2 cos(pi/22) - 0.9 = -0.8797...: a shift of 1 makes it PD.
  ASSERT_EQ(f.factorize(v, 1.0), FactorStatus::ok);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(21);
  const Eigen::MatrixXd shifted = a + Eigen::MatrixXd::Identity(21, 21);
  EXPECT_LT((f.solve(b) - shifted.ldlt().solve(b)).norm(), 1e-12 * b.norm());
}

TEST(SparseCholesky, LdltInertiaOfKnownIndefiniteMatrix) {
  for (double sigma : {0.9, 1.7, 2.5, 3.3}) {
    const Eigen::MatrixXd a = shifted_laplacian(21, sigma);
    assembly::SparsePattern p;
    Eigen::VectorXd v;
    to_sparse(a, p, v);
    SparseCholesky f(p, FactorMethod::simplicial_ldlt);
    ASSERT_EQ(f.factorize(v), FactorStatus::ok) << sigma;
    const Inertia in = f.inertia();
    EXPECT_EQ(in.negative, analytic_negative_count(21, sigma)) << sigma;
    EXPECT_EQ(in.zero, 0);
    EXPECT_EQ(in.negative + in.positive, 21);
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(21, -1, 1);
    EXPECT_LT((f.solve(b) - a.fullPivLu().solve(b)).norm(), 1e-10 * b.norm());
  }
  EXPECT_EQ(analytic_negative_count(21, 0.9), 6);
}

TEST(SparseCholesky, ExactlySingularMatrixIsReported) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(4, 4);
  a.diagonal() << 1.0, 0.0, 2.0, 3.0;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  SparseCholesky llt(p, FactorMethod::supernodal_llt);
  EXPECT_EQ(llt.factorize(v), FactorStatus::not_positive_definite);
  SparseCholesky ldlt(p, FactorMethod::simplicial_ldlt);
  EXPECT_EQ(ldlt.factorize(v), FactorStatus::singular);
}

/// Dense reference: inertia of Z^T K Z with Z an orthonormal basis of null(C^T).
int dense_reduced_negative(const Eigen::MatrixXd& k, const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(k.rows()), m = static_cast<int>(c.cols());
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(c);
  const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd z = q.rightCols(n - m);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(z.transpose() * k * z);
  return static_cast<int>((eig.eigenvalues().array() < 0).count());
}

TEST(KktSolver, BorderedSolveMatchesDenseKkt) {
  const int n = 25, m = 2;
  const Eigen::MatrixXd k = shifted_laplacian(n, -0.3);
  Eigen::MatrixXd c(n, m);
  c.col(0).setOnes();
  c.col(1) = Eigen::VectorXd::LinSpaced(n, 0, 1);
  const Eigen::VectorXd rx = Eigen::VectorXd::LinSpaced(n, 1, -2), rc = Eigen::Vector2d(0.3, -0.1);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  KktSolver solver(p);
  const KktSolution s = solver.solve(v, c, rx, rc, KktOptions{});
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(s.shift, 0.0);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
  kkt.topLeftCorner(n, n) = k;
  kkt.topRightCorner(n, m) = c;
  kkt.bottomLeftCorner(m, n) = c.transpose();
  Eigen::VectorXd rhs(n + m);
  rhs << -rx, -rc;
  const Eigen::VectorXd ref = kkt.fullPivLu().solve(rhs);
  EXPECT_LT((s.dx - ref.head(n)).norm(), 1e-11);
  EXPECT_LT((s.dlambda - ref.tail(m)).norm(), 1e-11);
}

TEST(KktSolver, IndefiniteHessianWithPositiveReducedHessianTakesTheExactStep) {
  // K has one negative eigenvalue; constraining its eigenvector leaves a PD reduced
  // Hessian, so inertia control accepts tau = 0 (LDL^T path).
  const int n = 21;
  const Eigen::MatrixXd k = shifted_laplacian(n, 0.05);  // lambda_1 = 2 - 2cos(pi/22) - 0.05 < 0 < lambda_2
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(k);
  ASSERT_LT(eig.eigenvalues()[0], 0.0);
  ASSERT_GT(eig.eigenvalues()[1], 0.0);
  const Eigen::MatrixXd c = eig.eigenvectors().col(0);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  KktSolver solver(p);
  const KktSolution s = solver.solve(v, c, Eigen::VectorXd::Ones(n), Eigen::VectorXd::Zero(1), {});
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(s.shift, 0.0);
  EXPECT_EQ(s.reduced_negative, 0);
  const ConstrainedInertia ci = solver.constrained_inertia(v, c);
  EXPECT_EQ(ci.hessian.negative, 1);
  EXPECT_EQ(ci.negative, 0);
  EXPECT_EQ(ci.negative, dense_reduced_negative(k, c));

  // A generic constraint leaves the negative direction in the tangent space: the
  // reported inertia is 1 and inertia control shifts the step.
  Eigen::MatrixXd c2 = Eigen::VectorXd::LinSpaced(n, -1, 2);
  const ConstrainedInertia ci2 = solver.constrained_inertia(v, c2);
  EXPECT_EQ(ci2.negative, dense_reduced_negative(k, c2));
  EXPECT_EQ(ci2.negative, 1);
  const KktSolution s2 = solver.solve(v, c2, Eigen::VectorXd::Ones(n), Eigen::VectorXd::Zero(1), {});
  ASSERT_TRUE(s2.ok);
  EXPECT_GT(s2.shift, 0.0);
  EXPECT_EQ(s2.reduced_negative, 0);
  EXPECT_LT((c2.transpose() * s2.dx).norm(), 1e-10);  // linearised constraint still exact
  // Without inertia control the exact (saddle-seeking) step is taken.
  KktOptions exact;
  exact.inertia_control = false;
  const KktSolution s3 = solver.solve(v, c2, Eigen::VectorXd::Ones(n), Eigen::VectorXd::Zero(1), exact);
  ASSERT_TRUE(s3.ok);
  EXPECT_EQ(s3.shift, 0.0);
  EXPECT_EQ(s3.reduced_negative, 1);
}

TEST(KktSolver, DependentConstraintsAreSingular) {
  const int n = 10;
  const Eigen::MatrixXd k = shifted_laplacian(n, -1.0);
  Eigen::MatrixXd c(n, 2);
  c.col(0).setOnes();
  c.col(1) = 2.0 * c.col(0);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  KktSolver solver(p);
  const KktSolution s = solver.solve(v, c, Eigen::VectorXd::Ones(n), Eigen::Vector2d(1, 2), {});
  EXPECT_FALSE(s.ok);
  EXPECT_EQ(s.failure, "singular");
  EXPECT_FALSE(solver.constrained_inertia(v, c).known());
}

}  // namespace
}  // namespace memshell::solver
