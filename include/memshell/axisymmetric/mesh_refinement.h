#pragma once
// Error control of the collocation solution (collocation.h) and adaptive mesh refinement.
//
// As in bvp4c, the error is measured through the residual of the C1 cubic S that the
// collocation solution defines on each interval (values and slopes f at both ends): S
// satisfies the ODE at the mesh points and midpoints, so r(t) = S'(t) - f(t, S(t)) is
// sampled at the two other interior points of the 5-point Lobatto rule, t_i + h (1/2 +-
// sqrt(21)/14). The interval's error is max_k |r_k| / (1 + |f_k|) (relative to the size of
// the derivative, absolute where it is small); the global error of y is bounded by the
// residual times the conditioning of the problem, so the tolerance is a residual tolerance.
// Intervals above the tolerance are split into equal parts (2 to 4, from the O(h^3) decay
// of the residual), the new values come from S, and Newton starts again.

#include "memshell/axisymmetric/collocation.h"

namespace memshell::axisymmetric {

/// Per-interval scaled residual (N entries for N + 1 mesh points).
Eigen::VectorXd collocation_error(const BvpSystem& sys, const BvpSolution& s);

/// The cubic S of s evaluated at the points t_new (sorted, in [0, 1]); p is copied.
BvpSolution interpolate_solution(const BvpSystem& sys, const BvpSolution& s,
                                 const Eigen::VectorXd& t_new);

/// The mesh of s with every interval whose error exceeds tol split (values from S).
BvpSolution refine_solution(const BvpSystem& sys, const BvpSolution& s, const Eigen::VectorXd& err,
                            double tol);

struct AdaptiveOptions {
  double tolerance = 1e-8;  ///< on collocation_error
  int max_nodes = 40000;
  int max_refinements = 30;
  NewtonOptions newton;
};

struct AdaptiveReport {
  bool converged = false;     ///< Newton converged and the error is below the tolerance
  double max_error = 0.0;     ///< max collocation_error at the end
  int refinements = 0;        ///< mesh refinements made
  int newton_iterations = 0;  ///< summed over all meshes
  double residual = 0.0;      ///< Newton's last max |R|
};

/// Newton, error estimate, refinement, until the error is below opt.tolerance.
/// @param[in]     sys    the problem
/// @param[in]     extra  rows closing the system; must not depend on the mesh size except
///                       through x.size() (e.g. "this parameter equals a value")
/// @param[in,out] s      initial guess in, solution (on the final mesh) out
AdaptiveReport solve_adaptive(const BvpSystem& sys, const ExtraRows& extra,
                              const AdaptiveOptions& opt, BvpSolution& s);

}  // namespace memshell::axisymmetric
