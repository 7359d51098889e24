// The distributed LDL^T (PetscLdlt: MUMPS through PETSc) against dense Eigen and against the
// serial SparseLdlt: inertia, solves, the partial shift of a bordered matrix, singular and
// non-finite matrices, the KKT solver on either backend. Skipped in a build without PETSc;
// ctest also runs them on two processes (tests/CMakeLists.txt: solver_petsc_mpi2).

#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/kkt_solver.h"
#include "memshell/solver/linear_backend.h"
#include "memshell/solver/petsc_ldlt.h"
#include "memshell/solver/sparse_ldlt.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::shifted_laplacian;
using testing::to_sparse;

#define SKIP_WITHOUT_PETSC() \
  if (!petsc_available()) GTEST_SKIP() << "this build has no PETSc backend"

/// Q diag(lambda) Q^T, `negative` eigenvalues in [-2, -0.1], `zero` exact zeros, the rest
/// in [0.1, 2] (the same seed on every process gives the same matrix).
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

Eigen::MatrixXd random_matrix(int rows, int cols, std::mt19937& rng) {
  Eigen::MatrixXd b(rows, cols);
  for (int i = 0; i < b.size(); ++i) b.data()[i] = std::normal_distribution<double>()(rng);
  return b;
}

TEST(PetscLdlt, InertiaAndSolveOfRandomIndefiniteMatrices) {
  SKIP_WITHOUT_PETSC();
  std::mt19937 rng(7);
  for (const auto& [n, negative] : {std::pair{12, 0}, {12, 5}, {30, 1}, {30, 29}, {61, 23}}) {
    const Eigen::MatrixXd a = random_symmetric(n, negative, 0, rng);
    assembly::SparsePattern p;
    Eigen::VectorXd v;
    to_sparse(a, p, v);
    PetscLdlt f(p);
    ASSERT_EQ(f.factorize(v), FactorStatus::ok) << "n " << n << " negative " << negative;
    EXPECT_EQ(f.inertia().negative, negative);
    EXPECT_EQ(f.inertia().zero, 0);
    EXPECT_EQ(f.inertia().positive, n - negative);
    const Eigen::MatrixXd b = random_matrix(n, 3, rng);
    const Eigen::MatrixXd ref = a.fullPivLu().solve(b);
    EXPECT_LT((f.solve(b) - ref).norm(), 1e-10 * ref.norm());
  }
}

TEST(PetscLdlt, ShiftedLaplacianCountsTheEigenvaluesBelowTheShiftAsSparseLdltDoes) {
  SKIP_WITHOUT_PETSC();
  // tridiag(-1, 2, -1) has eigenvalues 2 - 2 cos(k pi / 201); below 1: k < 201 / 3.
  const int n = 200;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(n, 0.0), p, v);
  PetscLdlt f(p);
  SparseLdlt serial(p);
  for (const double sigma : {0.0, 0.5, 1.0 + 1e-3, 2.9}) {
    ASSERT_EQ(f.factorize(v, -sigma), FactorStatus::ok) << sigma;
    ASSERT_EQ(serial.factorize(v, -sigma), FactorStatus::ok) << sigma;
    int below = 0;
    for (int k = 1; k <= n; ++k) below += 2.0 - 2.0 * std::cos(k * M_PI / (n + 1)) < sigma;
    EXPECT_EQ(f.inertia().negative, below) << sigma;
    EXPECT_EQ(f.inertia().negative, serial.inertia().negative) << sigma;
    const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
    const Eigen::VectorXd x = f.solve(b), y = serial.solve(b);
    EXPECT_LT((x - y).norm(), 1e-10 * y.norm()) << sigma;
  }
}

TEST(PetscLdlt, ShiftsOnlyTheLeadingBlockOfABorderedMatrix) {
  SKIP_WITHOUT_PETSC();
  // [A c; c^T 0] with A positive definite: one negative eigenvalue; the shift on A alone
  // keeps the zero block zero (SparseLdlt's contract).
  std::mt19937 rng(3);
  const int n = 20;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 1, n + 1);
  k.topLeftCorner(n, n) = random_symmetric(n, 0, 0, rng);
  k.block(0, n, n, 1) = random_matrix(n, 1, rng);
  k.block(n, 0, 1, n) = k.block(0, n, n, 1).transpose();
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  PetscLdlt f(p);
  const double tau = 0.7;
  ASSERT_EQ(f.factorize(v, tau, n), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, 1);
  Eigen::MatrixXd shifted = k;
  shifted.topLeftCorner(n, n) += tau * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd b = random_matrix(n + 1, 2, rng);
  const Eigen::MatrixXd ref = shifted.fullPivLu().solve(b);
  EXPECT_LT((f.solve(b) - ref).norm(), 1e-10 * ref.norm());
}

TEST(PetscLdlt, PatternWithoutSomeDiagonalsIsShiftedAll) {
  SKIP_WITHOUT_PETSC();
  // [[0 1] [1 0]] (no diagonal entries) + 2 I: eigenvalues 1 and 3.
  assembly::SparsePattern p;
  p.size = 2;
  p.column_starts = {0, 0, 1};
  p.row_indices = {0};
  const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, 1.0);
  PetscLdlt f(p);
  ASSERT_EQ(f.factorize(v, 2.0), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, 0);
  const Eigen::Vector2d x = f.solve(Eigen::Vector2d(3.0, 3.0));
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_NEAR(x[1], 1.0, 1e-14);
  ASSERT_EQ(f.factorize(v, 0.0), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, 1);
}

TEST(PetscLdlt, SingularAndNonFiniteMatricesAreReported) {
  SKIP_WITHOUT_PETSC();
  std::mt19937 rng(11);
  const Eigen::MatrixXd a = random_symmetric(25, 4, 1, rng);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  PetscLdlt f(p);
  EXPECT_EQ(f.factorize(v), FactorStatus::singular);
  EXPECT_GE(f.inertia().zero, 1);
  Eigen::VectorXd bad = v;
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(f.factorize(bad), FactorStatus::failed);
  // Factorisable again after both.
  ASSERT_EQ(f.factorize(v, 0.05), FactorStatus::ok);
  EXPECT_EQ(f.inertia().negative, 4);
}

TEST(PetscLdlt, StatisticsCountTheDenseFactor) {
  SKIP_WITHOUT_PETSC();
  // A dense n x n matrix: L has n (n + 1) / 2 entries, the elimination about n^3 / 3 flops.
  std::mt19937 rng(13);
  const int n = 40;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(random_symmetric(n, 7, 0, rng), p, v);
  PetscLdlt f(p);
  ASSERT_EQ(f.factorize(v), FactorStatus::ok);
  const FactorStatistics st = f.statistics();
  EXPECT_GE(st.entries, n * (n + 1) / 2.0);
  EXPECT_LE(st.entries, 1.5 * n * n);
  EXPECT_GT(st.flops, 0.2 * n * n * n);
  EXPECT_LT(st.flops, 2.0 * n * n * n);
  EXPECT_GE(st.peak_mb_total, st.peak_mb_max);
}

TEST(PetscLdlt, KktSolverGivesTheSerialStepAndInertia) {
  SKIP_WITHOUT_PETSC();
  // An indefinite K (3 negative eigenvalues) with 2 constraint columns: the exact step
  // without inertia control, the shifted one with it, and the constrained inertia.
  std::mt19937 rng(5);
  const int n = 40, m = 2;
  const Eigen::MatrixXd a = random_symmetric(n, 3, 0, rng);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(a, p, v);
  const Eigen::MatrixXd c = random_matrix(n, m, rng);
  const Eigen::VectorXd r_x = random_matrix(n, 1, rng), r_c = random_matrix(m, 1, rng);
  KktSolver serial(p), petsc(p, 0, {}, LinearBackend::petsc);
  for (const bool control : {false, true}) {
    KktOptions o;
    o.inertia_control = control;
    const KktSolution s = serial.solve(v, c, r_x, r_c, o);
    const KktSolution d = petsc.solve(v, c, r_x, r_c, o);
    ASSERT_TRUE(s.ok && d.ok) << control;
    EXPECT_EQ(d.reduced_negative, s.reduced_negative);
    // (The factorisation counts differ: the serial search tries the LL^T first.)
    EXPECT_DOUBLE_EQ(d.shift, s.shift);
    EXPECT_LT((d.dx - s.dx).norm(), 1e-10 * s.dx.norm());
    EXPECT_LT((d.dlambda - s.dlambda).norm(), 1e-10 * s.dlambda.norm());
  }
  const ConstrainedInertia s = serial.constrained_inertia(v, c);
  const ConstrainedInertia d = petsc.constrained_inertia(v, c);
  ASSERT_TRUE(s.known());
  EXPECT_EQ(d.negative, s.negative);
  EXPECT_EQ(d.hessian.negative, 3);
}

}  // namespace
}  // namespace memshell::solver
