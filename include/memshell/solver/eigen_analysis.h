#pragma once
// Smallest eigenpairs of the constrained Hessian at a converged state.
//
// The constrained Hessian is the Hessian K of the Lagrangian L = E + sum_k lambda_k G_k on
// the free dofs (fixed dofs already eliminated by the assembler) restricted to the tangent
// space of the global constraints, T = null(C^T) (C: n x m constraint gradients). With Z an
// orthonormal basis of T, its eigenpairs are those of Z^T K Z; in the full space
//     K phi + C nu = mu phi,   C^T phi = 0                                        (1)
// (nu: the multiplier response, a by-product). Euclidean metric on the free control-point
// dofs: the values mu (pN/nm) depend on the mesh, their signs do not (Sylvester's law:
// the number of negative mu is the inertia KktSolver::constrained_inertia reports).
//
// Method: shift-invert Lanczos (Spectra::SymEigsShiftSolver). The operator is
//     x -> y,   [K - sigma I   C] [y]   [P x]
//               [C^T          0] [z] = [ 0 ],     P = I - C (C^T C)^{-1} C^T,
// i.e. y = (P (K - sigma I) P)^{-1} P x on T, with eigenvalues 1 / (mu - sigma); span(C)
// maps to 0 and never competes with the largest |1 / (mu - sigma)|. The bordered system is
// solved by the Schur complement S = C^T (K - sigma I)^{-1} C (one factorisation of
// K - sigma I per call, one sparse solve per Lanczos step), as in KktSolver.
//
// The shift: sigma = -initial_shift * max_ij |K_ij| first; the number of mu below sigma is
// neg(K - sigma I) - neg(S) (Haynsworth, see kkt_solver.h). While it is positive, sigma is
// moved down by shift_growth, so that sigma lies below every mu and the largest
// 1/(mu - sigma) are the smallest mu (not merely the ones nearest sigma).

#include <string>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/core/stop_token.h"

namespace memshell::assembly {
class Assembler;
}

namespace memshell::solver {

struct EigenOptions {
  /// Number of smallest eigenpairs wanted (>= 1).
  int count = 3;
  /// Relative accuracy of the Ritz values of the shift-inverted operator (Spectra's tol).
  double tolerance = 1e-8;
  /// Lanczos restarts before giving up.
  int max_restarts = 500;
  /// Krylov dimension; 0 = max(2 count + 1, 20) (capped by n).
  int krylov_dimension = 0;
  /// First shift -sigma relative to max_ij |K_ij| (dimensionless, > 0).
  double initial_shift = 1e-6;
  /// Factor applied to |sigma| while eigenvalues lie below sigma.
  double shift_growth = 10.0;
  int max_shift_attempts = 30;
  /// Seed of the (projected) random start vector: results are reproducible.
  unsigned seed = 7;
  /// Read before every factorisation and every application of the shift-inverted operator
  /// (one pair of triangular solves): a stop throws Interrupted.
  StopToken stop;
};

struct EigenResult {
  bool ok = false;
  /// Why it failed ("" when ok): e.g. "singular", "not converged".
  std::string failure;
  /// The smallest eigenvalues mu of (1), ascending (pN/nm).
  Eigen::VectorXd values;
  /// n x count modes on the free dofs: unit 2-norm, C^T phi = 0, column j goes with values[j].
  Eigen::MatrixXd vectors;
  /// m x count multiplier responses nu of (1).
  Eigen::MatrixXd multipliers;
  /// The shift sigma used (pN/nm), below all mu.
  double shift = 0.0;
  /// Dofs left out: no energy term and no constraint touches them (their row of K and of C
  /// is exactly zero, e.g. ghost control points outside every element's support); each
  /// would be an exact zero eigenvalue. Their mode entries are 0.
  int inactive_dofs = 0;
  /// Factorisations of K - sigma I, operator applications, wall time (s).
  int factorizations = 0;
  int operations = 0;
  double seconds = 0.0;
};

/// Smallest eigenpairs of the constrained Hessian (1).
/// @param[in] pattern   upper-triangular CSC pattern of K (n x n)
/// @param[in] k_values  nnz values of K in pattern order (pN/nm)
/// @param[in] c         n x m constraint gradients (m may be 0), full column rank
/// @param[in] options   count, tolerance, shift strategy
/// A count >= n - m is reduced to n - m - 1 (Lanczos needs a larger space); the result
/// then holds fewer pairs. Dofs with an exactly zero row in K and C are left out (see
/// EigenResult::inactive_dofs): they carry no energy, so they are no part of the stability
/// question, and would otherwise fill the smallest eigenvalues with exact zeros.
EigenResult smallest_eigenpairs(const assembly::SparsePattern& pattern,
                                const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                                const EigenOptions& options = {});

/// A free-dof mode as a displacement field of all control points (control_count x 3, nm per
/// unit amplitude; fixed dofs are 0).
Eigen::MatrixX3d mode_displacement(const assembly::Assembler& assembler,
                                   const Eigen::Ref<const Eigen::VectorXd>& free_mode);

}  // namespace memshell::solver
