// Critical points (critical_points.h): detection, Illinois location against an exactly known
// pitchfork, and the limit point / bifurcation classification.

#include <cmath>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "memshell/solver/critical_points.h"
#include "memshell/solver/eigen_analysis.h"
#include "memshell/solver/kkt_solver.h"
#include "solver/test_matrices.h"

namespace memshell::solver {
namespace {

using testing::to_sparse;

// Toy with a pitchfork, n + 1 dofs (x, y_1..y_n) and one constraint sum(y) = 0:
//   E(x, y; p) = 1/2 (x - p)^2 + 1/2 y^T (L - x^2 I) y + 1/4 sum y_i^4,
// L = tridiag(-1, 2, -1). The symmetric branch y = 0, x = p has the Hessian
// diag(1, L - p^2 I) and dF/dp = (-1, 0, ..., 0; 0): its constrained smallest eigenvalue
// mu(p) = lambda_1 - p^2 (lambda_1: smallest eigenvalue of L on sum(y) = 0) vanishes at
// p* = sqrt(lambda_1), where the mode lives in y, orthogonal to dF/dp: a bifurcation
// (the branches y != 0 start there).
struct Pitchfork {
  int n = 40;
  Eigen::MatrixXd c;  // (n + 1) x 1
  Pitchfork() {
    c = Eigen::MatrixXd::Zero(n + 1, 1);
    c.bottomRows(n).setOnes();
  }
  Eigen::MatrixXd hessian(double p) const {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 1, n + 1);
    k(0, 0) = 1.0;
    for (int i = 1; i <= n; ++i) {
      k(i, i) = 2.0 - p * p;
      if (i < n) k(i, i + 1) = k(i + 1, i) = -1.0;
    }
    return k;
  }
  /// lambda_1 of L restricted to sum(y) = 0, by a dense eigen solve.
  double lambda1() const {
    const Eigen::MatrixXd l = hessian(0.0).bottomRightCorner(n, n);
    const Eigen::MatrixXd q =
        Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd(c.bottomRows(n))).householderQ();
    const Eigen::MatrixXd z = q.rightCols(n - 1);
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(z.transpose() * l * z).eigenvalues()[0];
  }
  StabilitySample sample(double p, EigenResult* pairs = nullptr) const {
    assembly::SparsePattern pattern;
    Eigen::VectorXd v;
    to_sparse(hessian(p), pattern, v);
    const EigenResult r = smallest_eigenpairs(pattern, v, c, {.count = 3, .tolerance = 1e-12});
    EXPECT_TRUE(r.ok) << r.failure;
    KktSolver kkt(pattern);
    StabilitySample s{p, r.values, kkt.constrained_inertia(v, c).negative};
    if (pairs) *pairs = r;
    return s;
  }
};

TEST(CriticalPoints, DetectsCountChangeAndSignChange) {
  StabilitySample a{0.0, Eigen::Vector2d(0.5, 1.0), 0}, b{1.0, Eigen::Vector2d(-0.1, 1.0), 1};
  EXPECT_TRUE(crosses_critical(a, b));
  EXPECT_FALSE(crosses_critical(a, a));
  b.negative = -1;  // unknown count: the sign of the smallest eigenvalue decides
  EXPECT_TRUE(crosses_critical(a, b));
  b.eigenvalues[0] = 0.1;
  EXPECT_FALSE(crosses_critical(a, b));
  a.negative = 1;  // a second eigenvalue turning negative changes the count only
  b.negative = 2;
  EXPECT_TRUE(crosses_critical(a, b));
}

TEST(CriticalPoints, LocatesThePitchforkExactly) {
  const Pitchfork toy;
  const double p_star = std::sqrt(toy.lambda1());
  const StabilitySample a = toy.sample(0.0), b = toy.sample(0.2);
  ASSERT_EQ(a.negative, 0);
  ASSERT_EQ(b.negative, 1);
  ASSERT_TRUE(crosses_critical(a, b));
  int calls = 0;
  const CriticalLocation loc = locate_critical(
      a, b,
      [&](double p) -> std::optional<StabilitySample> {
        ++calls;
        return toy.sample(p);
      },
      {.tolerance = 1e-10, .max_samples = 30});
  ASSERT_TRUE(loc.ok);
  EXPECT_EQ(loc.index, 0);
  EXPECT_NEAR(loc.parameter, p_star, 1e-9 * p_star);
  EXPECT_LT(loc.samples, 34);  // fewer than bisection's log2(0.2 / 1e-11) = 34
  EXPECT_EQ(loc.samples, calls);
  EXPECT_LT(std::abs(loc.eigenvalue), 1e-6);

  // The mode at p*: orthogonal to dF/dp = (-1, 0, ...; 0) -> bifurcation.
  EigenResult pairs;
  toy.sample(loc.parameter, &pairs);
  Eigen::VectorXd q(toy.n + 2);
  q << pairs.vectors.col(0), pairs.multipliers.col(0);
  Eigen::VectorXd dF = Eigen::VectorXd::Zero(toy.n + 2);
  dF[0] = -1.0;
  const Classification cl = classify_critical(q, dF);
  EXPECT_EQ(cl.type, CriticalType::bifurcation);
  EXPECT_LT(cl.cosine, 1e-8);
}

TEST(CriticalPoints, FailedSamplesFallBackToBisection) {
  const Pitchfork toy;
  const double p_star = std::sqrt(toy.lambda1());
  const StabilitySample a = toy.sample(0.0), b = toy.sample(0.2);
  // Every other re-solve "does not converge": the bracket still closes on p*.
  int calls = 0;
  const CriticalLocation loc = locate_critical(
      a, b,
      [&](double p) -> std::optional<StabilitySample> {
        if (++calls % 2 == 1) return std::nullopt;
        return toy.sample(p);
      },
      {.tolerance = 1e-6, .max_samples = 60});
  ASSERT_TRUE(loc.ok);
  EXPECT_NEAR(loc.parameter, p_star, 1e-6);
  EXPECT_LT(loc.lower.parameter, p_star);
  EXPECT_GT(loc.upper.parameter, p_star);
}

TEST(CriticalPoints, CountOnlyBracketBisects) {
  // No eigenvalues computed: bisection on the negative count (critical at p = 0.3).
  const auto sample = [](double p) -> std::optional<StabilitySample> {
    return StabilitySample{p, Eigen::VectorXd(), p < 0.3 ? 0 : 1};
  };
  const CriticalLocation loc =
      locate_critical(*sample(0.0), *sample(1.0), sample, {.tolerance = 1e-4, .max_samples = 40});
  ASSERT_TRUE(loc.ok);
  EXPECT_NEAR(loc.parameter, 0.3, 1e-4);
  EXPECT_LE(loc.samples, 14);  // log2(1e4) = 13.3
}

TEST(CriticalPoints, FoldIsALimitPoint) {
  // E = x^3 / 3 - p x + 1/2 y^T L y: the branch x = sqrt(p) folds at p = 0, where
  // K = diag(0, L), the null mode is e_x and dF/dp = -e_x: not orthogonal -> limit point.
  // The dofs (x, y_1) are rotated by a Givens rotation G (K -> G K G^T, dF/dp -> G dF/dp)
  // so that no row of K is exactly zero (such a dof would be left out as inactive).
  const int n = 30;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 1, n + 1);
  for (int i = 1; i <= n; ++i) {
    k(i, i) = 2.0;
    if (i < n) k(i, i + 1) = k(i + 1, i) = -1.0;
  }
  Eigen::MatrixXd g = Eigen::MatrixXd::Identity(n + 1, n + 1);
  g(0, 0) = g(1, 1) = std::cos(0.3);
  g(0, 1) = -std::sin(0.3);
  g(1, 0) = std::sin(0.3);
  k = (g * k * g.transpose()).eval();
  assembly::SparsePattern pattern;
  Eigen::VectorXd v;
  to_sparse(k, pattern, v);
  const EigenResult r = smallest_eigenpairs(pattern, v, Eigen::MatrixXd(n + 1, 0), {.count = 1});
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.inactive_dofs, 0);
  EXPECT_NEAR(r.values[0], 0.0, 1e-10);
  Eigen::VectorXd dF = Eigen::VectorXd::Zero(n + 1);
  dF[0] = -1.0;
  dF = (g * dF).eval();
  const Classification cl = classify_critical(r.vectors.col(0), dF);
  EXPECT_EQ(cl.type, CriticalType::limit_point);
  EXPECT_NEAR(cl.cosine, 1.0, 1e-10);
  EXPECT_STREQ(to_string(cl.type), "limit_point");
  // No load derivative at all: nothing drives the mode -> bifurcation.
  EXPECT_EQ(classify_critical(r.vectors.col(0), Eigen::VectorXd::Zero(n + 1)).type,
            CriticalType::bifurcation);
}

}  // namespace
}  // namespace memshell::solver
