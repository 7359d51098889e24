#pragma once
// Test fixtures for physics terms: synthetic elements with a dense, smooth polynomial basis
// (the chain rule of pointwise_term.h holds for any basis B, so derivative tests need not
// wait for the Loop basis), finite-difference checks of gradients and Hessians, and a
// "jet element" whose control points are the jet itself (basis = identity), for checks
// of a density at an analytic point.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "memshell/discretisation/element_basis.h"
#include "memshell/physics/term.h"

namespace memshell::physics::testing {

/// Monomials xi1^p xi2^q used as the underlying basis (12 of them, degree <= 4).
inline constexpr int monomial_powers[12][2] = {{0, 0}, {1, 0}, {0, 1}, {2, 0}, {1, 1}, {0, 2},
                                               {3, 0}, {2, 1}, {1, 2}, {0, 3}, {4, 0}, {0, 4}};

/// 12 x 6 values and derivatives of the monomials at (s, t).
inline Eigen::Matrix<double, 12, 6> monomials(double s, double t) {
  Eigen::Matrix<double, 12, 6> m;
  auto pw = [](double b, int e) { return e < 0 ? 0.0 : std::pow(b, e); };
  for (int i = 0; i < 12; ++i) {
    const int p = monomial_powers[i][0], q = monomial_powers[i][1];
    m(i, 0) = pw(s, p) * pw(t, q);
    m(i, 1) = p * pw(s, p - 1) * pw(t, q);
    m(i, 2) = q * pw(s, p) * pw(t, q - 1);
    m(i, 3) = p * (p - 1) * pw(s, p - 2) * pw(t, q);
    m(i, 4) = p * q * pw(s, p - 1) * pw(t, q - 1);
    m(i, 5) = q * (q - 1) * pw(s, p) * pw(t, q - 2);
  }
  return m;
}

/// A synthetic element: basis N = M m(xi) with a random invertible M (so every basis
/// function is dense) whose functions sum to 1, and control points P = M^-T C so that x(xi) = sum_k C_k m_k(xi).
struct SyntheticElement {
  discretisation::ElementBasis basis;
  Eigen::Matrix<double, 12, 12> M;
  /// Control points of the surface with monomial coefficients C (12 x 3).
  Eigen::MatrixX3d points(const Eigen::Matrix<double, 12, 3>& C) const {
    return M.transpose().partialPivLu().solve(C);
  }
};

/// Triangle (3-point rule, weights sum 1/2) or boundary edge xi2 = 0 (3-point Gauss, weights
/// sum 1, edge_direction (1, 0) so that the triangle lies to the left).
inline SyntheticElement make_element(std::mt19937& rng, bool boundary) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SyntheticElement e;
  e.M = Eigen::Matrix<double, 12, 12>::Identity();
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) e.M(i, j) += 0.3 * u(rng);
  // Partition of unity (sum_i N_i = 1, as for Loop): rows of M sum to the constant
  // monomial, so that translating all control points translates the surface.
  e.M.row(11) = -e.M.topRows(11).colwise().sum();
  e.M(11, 0) += 1.0;
  std::vector<Eigen::Vector2d> pts;
  if (boundary) {
    const double g = std::sqrt(0.6);
    pts = {{0.5 * (1 - g), 0.0}, {0.5, 0.0}, {0.5 * (1 + g), 0.0}};
    e.basis.weights = {5.0 / 18, 8.0 / 18, 5.0 / 18};
    e.basis.edge_direction = Eigen::Vector2d(1.0, 0.0);
  } else {
    pts = {{1.0 / 6, 1.0 / 6}, {2.0 / 3, 1.0 / 6}, {1.0 / 6, 2.0 / 3}};
    e.basis.weights = {1.0 / 6, 1.0 / 6, 1.0 / 6};
  }
  const int nq = static_cast<int>(pts.size());
  Eigen::MatrixXd values(12, 6 * nq);
  e.basis.parameters.resize(nq, 2);
  for (int q = 0; q < nq; ++q) {
    values.middleCols(6 * q, 6) = e.M * monomials(pts[q][0], pts[q][1]);
    e.basis.parameters.row(q) = pts[q].transpose();
  }
  e.basis.set_values(std::move(values));
  for (int i = 0; i < 12; ++i) e.basis.controls.emplace_back(i);
  return e;
}

/// Monomial coefficients of a random smooth, curved, graph-like surface of size L (nm):
/// x ~ L (xi1, xi2, 0) + curvature amp * L * (random higher-order terms).
inline Eigen::Matrix<double, 12, 3> random_surface(std::mt19937& rng, double L = 1.0,
                                                   double amp = 0.3) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Matrix<double, 12, 3> C;
  for (int i = 0; i < 12; ++i)
    for (int c = 0; c < 3; ++c) C(i, c) = amp * L * u(rng);
  C.row(1) += Eigen::RowVector3d(L, 0, 0);
  C.row(2) += Eigen::RowVector3d(0, L, 0);
  return C;
}

/// Errors of the analytic gradient and Hessian against central differences.
struct FdErrors {
  double gradient = 0;   ///< |g - g_fd|_inf / |g|_inf
  double hessian = 0;    ///< |H - H_fd|_inf / |H|_inf
  double symmetry = 0;   ///< |H - H^T|_inf / |H|_inf
  double evaluate = 0;   ///< mismatch of evaluate() with energy/gradient/hessian
};

inline FdErrors fd_check(const Term& term, const discretisation::ElementBasis& basis,
                         const Eigen::MatrixX3d& X, const Eigen::MatrixX3d& x, double h,
                         int element = 0) {
  const int n = static_cast<int>(x.rows());
  auto energy_at = [&](const Eigen::MatrixX3d& y) {
    return term.energy(ElementState{basis, y, X, element});
  };
  auto gradient_at = [&](const Eigen::MatrixX3d& y) {
    Eigen::VectorXd g(3 * n);
    term.gradient(ElementState{basis, y, X, element}, g);
    return g;
  };
  const Eigen::VectorXd g = gradient_at(x);
  Eigen::MatrixXd H(3 * n, 3 * n);
  term.hessian(ElementState{basis, x, X, element}, H);
  Eigen::VectorXd gfd(3 * n);
  Eigen::MatrixXd Hfd(3 * n, 3 * n);
  for (int k = 0; k < 3 * n; ++k) {
    Eigen::MatrixX3d xp = x, xm = x;
    xp(k / 3, k % 3) += h;
    xm(k / 3, k % 3) -= h;
    gfd[k] = (energy_at(xp) - energy_at(xm)) / (2 * h);
    Hfd.col(k) = (gradient_at(xp) - gradient_at(xm)) / (2 * h);
  }
  FdErrors err;
  const double gs = std::max(g.lpNorm<Eigen::Infinity>(), 1e-300);
  // Hessian scale: |H|, or |g| / (1 nm) for terms whose Hessian vanishes (dead loads).
  const double hs = std::max({H.lpNorm<Eigen::Infinity>(), gs, 1e-300});
  err.gradient = (g - gfd).lpNorm<Eigen::Infinity>() / gs;
  err.hessian = (H - Hfd).lpNorm<Eigen::Infinity>() / hs;
  err.symmetry = (H - H.transpose()).lpNorm<Eigen::Infinity>() / hs;
  double E = 0;
  Eigen::VectorXd g2(3 * n);
  Eigen::MatrixXd H2(3 * n, 3 * n);
  term.evaluate(ElementState{basis, x, X, element}, true, true, E, g2, H2);
  err.evaluate = std::abs(E - energy_at(x)) / std::max(std::abs(E), 1e-300) +
                 (g2 - g).lpNorm<Eigen::Infinity>() / gs + (H2 - H).lpNorm<Eigen::Infinity>() / hs;
  return err;
}

/// An element whose 6 control points are the jet (x, a1, a2, a11, a12, a22) itself, with
/// one quadrature point of weight 1: its energy is the density at that jet.
inline discretisation::ElementBasis jet_basis() {
  discretisation::ElementBasis b;
  b.set_values(Eigen::MatrixXd::Identity(6, 6));
  b.weights = {1.0};
  b.parameters = Eigen::MatrixX2d::Zero(1, 2);
  for (int i = 0; i < 6; ++i) b.controls.emplace_back(i);
  return b;
}

/// Jet of the sphere x = R (sin th cos ph, sin th sin ph, cos th) at (th, ph), xi = (th, ph);
/// a_th x a_ph points outward.
inline Eigen::Matrix<double, 6, 3> sphere_jet(double R, double th, double ph) {
  Eigen::Matrix<double, 6, 3> j;
  const double st = std::sin(th), ct = std::cos(th), sp = std::sin(ph), cp = std::cos(ph);
  j.row(0) << R * st * cp, R * st * sp, R * ct;
  j.row(1) << R * ct * cp, R * ct * sp, -R * st;
  j.row(2) << -R * st * sp, R * st * cp, 0;
  j.row(3) << -R * st * cp, -R * st * sp, -R * ct;
  j.row(4) << -R * ct * sp, R * ct * cp, 0;
  j.row(5) << -R * st * cp, -R * st * sp, 0;
  return j;
}

/// worst <- the componentwise maximum of worst and e.
inline void keep_worst(FdErrors& worst, const FdErrors& e) {
  worst.gradient = std::max(worst.gradient, e.gradient);
  worst.hessian = std::max(worst.hessian, e.hessian);
  worst.symmetry = std::max(worst.symmetry, e.symmetry);
  worst.evaluate = std::max(worst.evaluate, e.evaluate);
}

/// Prints the errors of a check (the numbers quoted in the report).
inline void print_fd(const char* label, const FdErrors& e) {
  std::printf("[fd] %-40s gradient %.2e  hessian %.2e  symmetry %.1e\n", label, e.gradient,
              e.hessian, e.symmetry);
}

/// Runs fd_check on `trials` random synthetic elements (surface or boundary) of size L and
/// returns the worst errors; prints them (the numbers quoted in the report).
template <class MakeTerm>
FdErrors worst_fd(const char* label, MakeTerm make_term, bool boundary, unsigned seed,
                  int trials = 3, double L = 1.0, int element = 0) {
  std::mt19937 rng(seed);
  FdErrors worst;
  for (int t = 0; t < trials; ++t) {
    const auto el = make_element(rng, boundary);
    const Eigen::MatrixX3d X = el.points(random_surface(rng, L));
    const Eigen::MatrixX3d x = el.points(random_surface(rng, L));
    const auto term = make_term();
    const FdErrors e = fd_check(*term, el.basis, X, x, 1e-6 * L, element);
    keep_worst(worst, e);
  }
  print_fd(label, worst);
  return worst;
}

/// The standard expectations on an FdErrors.
#define MEMSHELL_EXPECT_FD_OK(err)        \
  do {                                    \
    EXPECT_LT((err).gradient, 1e-6);      \
    EXPECT_LT((err).hessian, 1e-6);       \
    EXPECT_EQ((err).symmetry, 0.0);       \
    EXPECT_LT((err).evaluate, 1e-12);     \
  } while (false)

}  // namespace memshell::physics::testing
