// Critical points (critical_points.h): detection, Illinois location against an exactly known
// pitchfork, and the limit point / bifurcation classification.

#include <cmath>
#include <optional>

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

TEST(ParabolaVertex, FindsTheTurnOfAParabolaThroughThreePoints) {
  // p(s) = 0.3 - 2 (s - 1.7)^2 turns at s = 1.7, p = 0.3; points on both sides of the turn.
  const auto p = [](double s) { return 0.3 - 2.0 * (s - 1.7) * (s - 1.7); };
  const std::optional<double> v = parabola_vertex(1.0, p(1.0), 1.5, p(1.5), 2.25, p(2.25));
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, 0.3, 1e-14);
  // Unequal spacing in the other order of the points' slopes (a minimum of p).
  const auto q = [](double s) { return -1.0 + 0.5 * (s + 0.4) * (s + 0.4); };
  const std::optional<double> w = parabola_vertex(-1.0, q(-1.0), -0.1, q(-0.1), 0.05, q(0.05));
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(*w, -1.0, 1e-14);
}

TEST(ParabolaVertex, NothingForAStraightLineOrAVertexOutsideThePoints) {
  EXPECT_FALSE(parabola_vertex(0.0, 1.0, 1.0, 2.0, 3.0, 4.0).has_value());  // p = 1 + s
  // p = (s - 10)^2: its vertex at s = 10 lies beyond s2 = 2.
  const auto p = [](double s) { return (s - 10.0) * (s - 10.0); };
  EXPECT_FALSE(parabola_vertex(0.0, p(0.0), 1.0, p(1.0), 2.0, p(2.0)).has_value());
  // Two points at the same s: non-finite differences.
  EXPECT_FALSE(parabola_vertex(0.0, 0.0, 0.0, 1.0, 1.0, 0.0).has_value());
}

TEST(CentralDifference, ExactForLinearAndSecondOrderForCubicDependence) {
  const auto linear = [](double p) {
    Eigen::VectorXd f(2);
    f << 3.0 * p - 1.0, -0.5 * p;
    return f;
  };
  const Eigen::VectorXd d = central_difference(linear, 0.7, 1e-6);
  EXPECT_NEAR(d[0], 3.0, 1e-9);
  EXPECT_NEAR(d[1], -0.5, 1e-9);
  // F = p^3: the error of the central difference is h^2 F''' / 6 = h^2.
  const auto cubic = [](double p) { return Eigen::VectorXd::Constant(1, p * p * p); };
  for (double h : {1e-1, 5e-2}) {
    const double err = central_difference(cubic, 2.0, h)[0] - 12.0;
    EXPECT_NEAR(err, h * h, 1e-12) << "h " << h;
  }
}

TEST(AlignmentCosine, IsTheAbsoluteCosineAndZeroForAVanishingVector) {
  Eigen::VectorXd q(2), f(2);
  q << 1.0, 0.0;
  f << -1.0, 1.0;
  EXPECT_NEAR(alignment_cosine(q, f), 1.0 / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(alignment_cosine(q, Eigen::VectorXd::Zero(2)), 0.0);
  // classify_critical measures with it: orthogonal -> bifurcation, aligned -> limit point.
  f << 0.0, 2.0;
  EXPECT_EQ(classify_critical(q, f).type, CriticalType::bifurcation);
  EXPECT_EQ(classify_critical(q, q).type, CriticalType::limit_point);
}

}  // namespace
}  // namespace memshell::solver
