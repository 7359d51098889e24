// Smallest eigenpairs of the constrained Hessian (eigen_analysis.h) against exact values
// and against Eigen's dense SelfAdjointEigenSolver on Z^T K Z.

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/eigen_analysis.h"
#include "memshell/solver/kkt_solver.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::shifted_laplacian;
using testing::to_sparse;

/// A banded symmetric test matrix (bandwidth 3) with a spread of eigenvalues, minus s I.
Eigen::MatrixXd banded(int n, double s) {
  Eigen::MatrixXd a = shifted_laplacian(n, 0.0);
  for (int i = 0; i < n; ++i) {
    a(i, i) += 0.3 * std::sin(1.7 * i);
    if (i + 3 < n) a(i, i + 3) = a(i + 3, i) = 0.2 * std::cos(0.9 * i);
  }
  return a - s * Eigen::MatrixXd::Identity(n, n);
}

/// Dense reference: eigenpairs of Z^T K Z, Z an orthonormal basis of null(C^T).
struct DenseReference {
  Eigen::VectorXd values;
  Eigen::MatrixXd modes;  // Z * eigenvectors, n x (n - m)
};
DenseReference dense_reference(const Eigen::MatrixXd& k, const Eigen::MatrixXd& c) {
  const int n = static_cast<int>(k.rows());
  const int m = static_cast<int>(c.cols());
  Eigen::MatrixXd z;
  if (m == 0) {
    z = Eigen::MatrixXd::Identity(n, n);
  } else {
    const Eigen::MatrixXd qfull = Eigen::HouseholderQR<Eigen::MatrixXd>(c).householderQ();
    z = qfull.rightCols(n - m);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(z.transpose() * k * z);
  return {eig.eigenvalues(), z * eig.eigenvectors()};
}

/// Two global constraints: a "volume" (all ones) and a smooth "area" gradient.
Eigen::MatrixXd two_constraints(int n) {
  Eigen::MatrixXd c(n, 2);
  for (int i = 0; i < n; ++i) {
    c(i, 0) = 1.0;
    c(i, 1) = std::cos(0.05 * i) + 0.1 * i / n;
  }
  return c;
}

void expect_matches_dense(const Eigen::MatrixXd& k, const Eigen::MatrixXd& c, int count,
                          double tol) {
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  EigenOptions o;
  o.count = count;
  o.tolerance = 1e-10;
  const EigenResult r = smallest_eigenpairs(p, v, c, o);
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_EQ(r.values.size(), count);
  const DenseReference ref = dense_reference(k, c);
  const double scale = k.cwiseAbs().maxCoeff();
  for (int j = 0; j < count; ++j) {
    EXPECT_NEAR(r.values[j], ref.values[j], tol * scale) << "eigenvalue " << j;
    const Eigen::VectorXd phi = r.vectors.col(j);
    EXPECT_NEAR(phi.norm(), 1.0, 1e-12);
    if (c.cols() > 0) {
      EXPECT_LT((c.transpose() * phi).norm(), 1e-10 * c.norm());
    }
    // Same mode up to sign (the test spectra are simple).
    EXPECT_NEAR(std::abs(phi.dot(ref.modes.col(j))), 1.0, 1e-7) << "mode " << j;
    // Residual of (1): K phi + C nu - mu phi = 0.
    Eigen::VectorXd res = k * phi - r.values[j] * phi;
    if (c.cols() > 0) res += c * r.multipliers.col(j);
    EXPECT_LT(res.norm(), 1e-7 * scale) << "residual of mode " << j;
  }
  EXPECT_LT(r.shift, r.values[0]);
}

TEST(EigenAnalysis, LaplacianWithoutConstraintsMatchesExactEigenvalues) {
  const int n = 80;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(n, 0.0), p, v);
  const EigenResult r = smallest_eigenpairs(p, v, Eigen::MatrixXd(n, 0), {.count = 4});
  ASSERT_TRUE(r.ok) << r.failure;
  for (int k = 1; k <= 4; ++k)
    EXPECT_NEAR(r.values[k - 1], 2.0 - 2.0 * std::cos(k * M_PI / (n + 1)), 1e-11);
  // The first mode is sin(pi i / (n + 1)) up to normalisation.
  Eigen::VectorXd s(n);
  for (int i = 0; i < n; ++i) s[i] = std::sin(M_PI * (i + 1) / (n + 1));
  EXPECT_NEAR(std::abs(r.vectors.col(0).dot(s.normalized())), 1.0, 1e-10);
}

TEST(EigenAnalysis, AStopThrowsInterrupted) {
  const int n = 80;
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(n, 0.0), p, v);
  std::atomic<int> flag{15};
  EXPECT_THROW(smallest_eigenpairs(p, v, Eigen::MatrixXd(n, 0), {.count = 4, .stop = StopToken(&flag)}),
               Interrupted);
  flag = 0;
  EXPECT_TRUE(smallest_eigenpairs(p, v, Eigen::MatrixXd(n, 0), {.count = 4, .stop = StopToken(&flag)}).ok);
}

TEST(EigenAnalysis, SpdWithConstraintsMatchesDenseReducedHessian) {
  const int n = 60;
  expect_matches_dense(banded(n, -0.5), two_constraints(n), 3, 1e-10);
}

TEST(EigenAnalysis, IndefiniteReducedHessianMatchesDense) {
  // Two to three negative eigenvalues of Z^T K Z: sigma must be moved below them.
  const int n = 60;
  const Eigen::MatrixXd k = banded(n, 0.05);
  const Eigen::MatrixXd c = two_constraints(n);
  const DenseReference ref = dense_reference(k, c);
  ASSERT_LT(ref.values[1], 0.0);  // the case is what it claims
  expect_matches_dense(k, c, 4, 1e-10);
}

TEST(EigenAnalysis, IndefiniteHessianWithPositiveReducedHessian) {
  // K = L - 3 e e^T / n... with the indefinite direction e = ones removed by C = e:
  // K has one negative eigenvalue, Z^T K Z is positive definite (a tension multiplier
  // does this to a vesicle's Hessian).
  const int n = 50;
  Eigen::MatrixXd k = banded(n, -0.2);
  const Eigen::VectorXd e = Eigen::VectorXd::Ones(n);
  k -= 3.0 * e * e.transpose() / n;
  Eigen::MatrixXd c = e;
  ASSERT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(k).eigenvalues()[0], 0.0);
  expect_matches_dense(k, c, 3, 1e-10);
}

TEST(EigenAnalysis, NegativeCountAgreesWithConstrainedInertia) {
  const int n = 60;
  const Eigen::MatrixXd k = banded(n, 0.05);
  const Eigen::MatrixXd c = two_constraints(n);
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  KktSolver kkt(p);
  const ConstrainedInertia in = kkt.constrained_inertia(v, c);
  ASSERT_TRUE(in.known());
  ASSERT_GT(in.negative, 0);
  const EigenResult r = smallest_eigenpairs(p, v, c, {.count = in.negative + 2});
  ASSERT_TRUE(r.ok) << r.failure;
  int negative = 0;
  for (int j = 0; j < r.values.size(); ++j) negative += r.values[j] < 0.0;
  EXPECT_EQ(negative, in.negative);
}

TEST(EigenAnalysis, DofsWithoutStiffnessAreLeftOut) {
  // Every third dof has a zero row and column in K and C (a control point no element uses):
  // the result is that of the active submatrix, not a list of exact zeros.
  const int n = 60;
  const Eigen::MatrixXd k_active = banded(n, -0.5);
  const Eigen::MatrixXd c_active = two_constraints(n);
  const int n_full = n + n / 2;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n_full, n_full), c = Eigen::MatrixXd::Zero(n_full, 2);
  std::vector<int> where;
  for (int i = 0, a = 0; i < n_full; ++i)
    if (i % 3 != 2) where.push_back(i), ++a;
  ASSERT_EQ(static_cast<int>(where.size()), n);
  for (int a = 0; a < n; ++a) {
    c.row(where[a]) = c_active.row(a);
    for (int b = 0; b < n; ++b) k(where[a], where[b]) = k_active(a, b);
  }
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(k, p, v);
  const EigenResult r = smallest_eigenpairs(p, v, c, {.count = 3, .tolerance = 1e-10});
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.inactive_dofs, n / 2);
  const DenseReference ref = dense_reference(k_active, c_active);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(r.values[j], ref.values[j], 1e-10 * k.cwiseAbs().maxCoeff());
    for (int i = 2; i < n_full; i += 3) EXPECT_EQ(r.vectors(i, j), 0.0);
  }
}

TEST(EigenAnalysis, TooSmallProblemReportsFailure) {
  assembly::SparsePattern p;
  Eigen::VectorXd v;
  to_sparse(shifted_laplacian(3, 0.0), p, v);
  Eigen::MatrixXd c = Eigen::MatrixXd::Ones(3, 2);
  c(0, 1) = 0.0;
  const EigenResult r = smallest_eigenpairs(p, v, c, {.count = 2});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failure.empty());
}

}  // namespace
}  // namespace memshell::solver
