// Constraints inside the matrix (KktSolver with embedded constraints, the mesh gauge's
// system): the constrained inertia of [H J^T; J 0] against the eigenvalues of Z^T H Z, the
// shift kept off the zero block, the step against a dense solve, and the grouped pivot order.

#include <algorithm>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/bordered_eigen_analysis.h"
#include "memshell/solver/grouped_order.h"
#include "memshell/solver/kkt_solver.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::to_sparse;

/// [H J^T; J 0] for a symmetric H (n x n) and J (p x n).
Eigen::MatrixXd bordered(const Eigen::MatrixXd& h, const Eigen::MatrixXd& j) {
  const int n = static_cast<int>(h.rows()), p = static_cast<int>(j.rows());
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + p, n + p);
  k.topLeftCorner(n, n) = h;
  k.bottomLeftCorner(p, n) = j;
  k.topRightCorner(n, p) = j.transpose();
  return k;
}

int reduced_negative(const Eigen::MatrixXd& h, const Eigen::MatrixXd& j) {
  const int n = static_cast<int>(h.rows()), p = static_cast<int>(j.rows());
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(j.transpose()).householderQ();
  const Eigen::MatrixXd z = q.rightCols(n - p);
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(z.transpose() * h * z).eigenvalues();
  return static_cast<int>((e.array() < 0).count());
}

// H with three negative eigenvalues; J removes 0, 1 or 2 of them from the constrained space.
TEST(BorderedKkt, ConstrainedInertiaIsThatOfTheReducedHessian) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  const int n = 12, p = 4;
  Eigen::MatrixXd q = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
  q = Eigen::HouseholderQR<Eigen::MatrixXd>(q).householderQ();
  Eigen::VectorXd d = Eigen::VectorXd::LinSpaced(n, 1.0, 4.0);
  d.head(3) << -2.0, -1.0, -0.5;
  const Eigen::MatrixXd h = q * d.asDiagonal() * q.transpose();
  for (int removed = 0; removed <= 2; ++removed) {
    // Rows: the first `removed` negative eigenvectors, then random positive-space mixes.
    Eigen::MatrixXd j(p, n);
    for (int r = 0; r < p; ++r)
      j.row(r) = r < removed ? q.col(r).transpose()
                             : (q.col(3 + r) + 0.3 * q.col(4 + r)).transpose().eval();
    assembly::SparsePattern pat;
    Eigen::VectorXd v;
    to_sparse(bordered(h, j), pat, v);
    KktSolver kkt(pat, p);
    const ConstrainedInertia in = kkt.constrained_inertia(v, Eigen::MatrixXd(n + p, 0));
    EXPECT_EQ(in.negative, reduced_negative(h, j)) << removed;
    EXPECT_EQ(in.negative, 3 - removed);
    // The inertia-controlled step: the shift lands on H only, so the rows still hold.
    const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n + p, -1.0, 1.0);
    const KktSolution s = kkt.solve(v, Eigen::MatrixXd(n + p, 0), r, Eigen::VectorXd(0), KktOptions{});
    ASSERT_TRUE(s.ok) << s.failure;
    EXPECT_GT(s.shift, 0.0);
    EXPECT_LT((j * s.dx.head(n) + r.tail(p)).norm(), 1e-10);
    Eigen::MatrixXd shifted = bordered(h + s.shift * Eigen::MatrixXd::Identity(n, n), j);
    EXPECT_LT((shifted * s.dx + r).norm(), 1e-10 * r.norm());
  }
}

TEST(BorderedKkt, ExactStepWithoutShiftMatchesADenseSolve) {
  const int n = 8, p = 3;
  Eigen::MatrixXd h = testing::shifted_laplacian(n, -0.5);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(p, n);
  for (int r = 0; r < p; ++r) j(r, 2 * r) = 1.0, j(r, 2 * r + 1) = -0.5;
  assembly::SparsePattern pat;
  Eigen::VectorXd v;
  const Eigen::MatrixXd k = bordered(h, j);
  to_sparse(k, pat, v);
  std::vector<int> group(n + p);
  for (int i = 0; i < n; ++i) group[i] = i / 2;
  for (int r = 0; r < p; ++r) group[n + r] = r;
  KktSolver kkt(pat, p, grouped_amd_order(pat, group));
  const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(n + p, 1.0, 2.0);
  const KktSolution s = kkt.solve(v, Eigen::MatrixXd(n + p, 0), r, Eigen::VectorXd(0), KktOptions{});
  ASSERT_TRUE(s.ok) << s.failure;
  EXPECT_EQ(s.shift, 0.0);
  EXPECT_LT((s.dx - k.fullPivLu().solve(-r)).norm(), 1e-12 * s.dx.norm());
}

TEST(GroupedOrder, IsAPermutationThatKeepsEachGroupContiguousAndInOrder) {
  const int n = 9;
  Eigen::MatrixXd a = testing::shifted_laplacian(n, 0.0);
  a(0, 8) = a(8, 0) = -1.0;
  assembly::SparsePattern pat;
  Eigen::VectorXd v;
  to_sparse(a, pat, v);
  const std::vector<int> group = {2, 0, 1, 2, 0, 1, 2, 0, 1};
  const std::vector<int> order = grouped_amd_order(pat, group);
  std::vector<int> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i);
  for (int i = 0; i < n; ++i)
    for (int k = i + 1; k < n; ++k)
      if (group[i] == group[k]) {
        EXPECT_LT(order[i], order[k]);   // members keep their order
        EXPECT_LE(order[k] - order[i], 2);  // three members, contiguous
      }
}

}  // namespace
}  // namespace memshell::solver

namespace memshell::solver {
namespace {

// The smallest eigenvalues of H on null(J) ∩ null(C^T) against the dense Z^T H Z.
TEST(BorderedEigenpairs, MatchTheDenseReducedHessian) {
  std::mt19937 rng(13);
  std::normal_distribution<double> g;
  const int n = 30, p = 6, m = 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return g(rng); });
  const Eigen::MatrixXd h = 0.5 * (a + a.transpose()) + 2.0 * Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd j = Eigen::MatrixXd::NullaryExpr(p, n, [&] { return g(rng); });
  const Eigen::MatrixXd c = Eigen::MatrixXd::NullaryExpr(n, m, [&] { return g(rng); });
  assembly::SparsePattern pat;
  Eigen::VectorXd v;
  to_sparse(bordered(h, j), pat, v);
  const EigenResult r = smallest_bordered_eigenpairs(pat, v, p, c, {}, {.count = 3});
  ASSERT_TRUE(r.ok) << r.failure;
  Eigen::MatrixXd b(n, p + m);
  b << j.transpose(), c;
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(b).householderQ();
  const Eigen::MatrixXd z = q.rightCols(n - p - m);
  const Eigen::VectorXd e = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(z.transpose() * h * z).eigenvalues();
  ASSERT_LT(e[0], 0.0);  // the test covers negative eigenvalues too
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(r.values[k], e[k], 1e-8 * std::abs(e[k]) + 1e-10);
  EXPECT_LT((j * r.vectors).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((c.transpose() * r.vectors).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace memshell::solver
