#pragma once
// A two-point boundary value problem y'(t) = f(t, y, p), t in [0, 1], g(y(0), y(1), p) = 0,
// discretised by 3-stage Lobatto IIIA collocation (the Simpson / Hermite-cubic scheme of
// Kierzenka & Shampine's bvp4c, 4th order at the mesh points) and solved by damped Newton on
// the exact Jacobian of the discrete equations.
//
// On each interval [t_i, t_i+1], h = t_i+1 - t_i, the continuous cubic S with S(t_i) = y_i,
// S'(t_i) = f_i at both ends collocates the ODE at the midpoint:
//   y_m = (y_i + y_i+1)/2 - h/8 (f_i+1 - f_i),
//   Phi_i = y_i+1 - y_i - h/6 (f_i + 4 f(y_m) + f_i+1) = 0.
// The unknowns are the mesh values y_i (n each) and the parameters p (unknown constants such
// as the total arc length); the boundary conditions give n + n_p - n_extra rows and the caller
// supplies the remaining n_extra dense rows (a fixed load, or the arc-length equation of
// pseudo-arc-length continuation), so the same Newton serves plain solves and continuation.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>

namespace memshell::axisymmetric {

/// Where the right-hand side is evaluated: ends of [0, 1] may be singular points (a pole of
/// an axisymmetric surface), where f must be given by its limit.
enum class Where { interior, left_end, right_end };

/// The problem, as callbacks on Eigen vectors (n = y.size(), n_p = p.size()).
struct BvpSystem {
  int n = 0;         ///< ODE dimension
  int n_params = 0;  ///< unknown constant parameters
  /// f(t, y, p) with its Jacobians fy (n x n) and fp (n x n_params).
  std::function<void(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& p, Where where,
                     Eigen::VectorXd& f, Eigen::MatrixXd& fy, Eigen::MatrixXd& fp)>
      rhs;
  /// g(y(0), y(1), p), m rows, with Jacobians (m x n, m x n, m x n_params).
  std::function<void(const Eigen::VectorXd& ya, const Eigen::VectorXd& yb, const Eigen::VectorXd& p,
                     Eigen::VectorXd& g, Eigen::MatrixXd& ga, Eigen::MatrixXd& gb,
                     Eigen::MatrixXd& gp)>
      bc;
};

/// A discrete solution: mesh 0 = t_0 < ... < t_N = 1, values Y (n x (N+1)), parameters p.
struct BvpSolution {
  Eigen::VectorXd t;
  Eigen::MatrixXd Y;
  Eigen::VectorXd p;
  int nodes() const { return static_cast<int>(t.size()); }
};

/// Extra rows closing the system: r(x) (n_extra) and dr/dx (n_extra x x.size()), where
/// x = [Y(:, 0); Y(:, 1); ...; Y(:, N); p] is the flattened unknown vector.
using ExtraRows =
    std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& drdx)>;

/// Flattens a solution into x (layout above) and back.
Eigen::VectorXd flatten(const BvpSolution& s);
void unflatten(const Eigen::VectorXd& x, BvpSolution& s);

/// The discrete residual [g; Phi_0; ...; Phi_N-1; extra] and its exact sparse Jacobian.
/// @param[in]  sys    the problem
/// @param[in]  s      current iterate (mesh, values, parameters)
/// @param[in]  extra  the caller's rows (may be empty when g already has n + n_p rows)
/// @param[out] R      residual, n (N+1) + n_p rows
/// @param[out] J      Jacobian (square), or left untouched if J == nullptr
/// @param[out] C      if given, the extra rows' dense Jacobian goes here and J holds, in each
///                    extra row, only that row's largest entry (the sparse surrogate that
///                    newton_collocation corrects by a rank-one update)
void collocation_residual(const BvpSystem& sys, const BvpSolution& s, const ExtraRows& extra,
                          Eigen::VectorXd& R, Eigen::SparseMatrix<double>* J,
                          Eigen::MatrixXd* C = nullptr);

struct NewtonOptions {
  double tolerance = 1e-11;  ///< on max |R| and on the scaled step
  int max_iterations = 40;
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0.0;  ///< max |R| at the end
};

/// Damped Newton on the collocation equations (sparse LU, backtracking on |R|_2). A dense
/// extra row (the arc-length equation) would fill the sparse LU completely, so it is
/// factorised with that row replaced by its largest entry, and the difference is put back by
/// the Sherman-Morrison formula (two solves with one factorisation).
/// Never throws on non-convergence: the report says, and s holds the last iterate.
NewtonReport newton_collocation(const BvpSystem& sys, const ExtraRows& extra,
                                const NewtonOptions& opt, BvpSolution& s);

}  // namespace memshell::axisymmetric
