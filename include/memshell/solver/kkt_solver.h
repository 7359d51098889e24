#pragma once
// The Newton system of the constrained problem:
//
//     [ K    C ] [ dx ]     [ r_x ]      K   = free Hessian of L = E + sum_k lambda_k (G_k - G_k0)
//     [ C^T  0 ] [ dl ] = - [ r_c ],     C   = n x m constraint gradients dG_k/du (dense)
//                                        r_x = dE/du + C lambda,  r_c = G - G0
//
// solved by the Schur complement with one factorisation of K (m + 1 sparse solves and a
// dense m x m system S = C^T K^{-1} C); m = 0 is the unconstrained Newton step K dx = -r_x.
//
// Inertia control (on by default; the minimisation setting): the step must come from a
// system whose Hessian restricted to the constraint tangent space {dx : C^T dx = 0} is
// positive definite, otherwise Newton heads for saddles and maxima. The restricted
// inertia follows from Sylvester's law and Haynsworth's inertia additivity: for K and S
// nonsingular and C of full rank,
//     In([K C; C^T 0]) = In(K) + In(-S) = In(Z^T K Z) + (m, m, 0)
//  => neg(Z^T K Z) = neg(K) - neg(S)                               (Z: basis of null(C^T)).
// So K itself may be indefinite (a tension multiplier can make it so) while the reduced
// Hessian is positive definite; then the exact Newton step is used. Otherwise the
// diagonal shift K + tau I is increased (tau = 0, tau0, tau0 * growth, ...) until the
// reduced Hessian is positive definite — regularised Newton with inertia control in the
// manner of IPOPT's inertia correction (Wächter & Biegler 2006, sec. 3.1). The first
// attempt at every tau is the supernodal LL^T (if K + tau I is PD, neg(K) = neg(S) = 0);
// the simplicial LDL^T is used only when that fails and m > 0. Without inertia control
// (root finding on unstable branches) the exact step at tau = 0 is taken whenever K and S
// are nonsingular.
//
// What is reported as "negative eigenvalues of the constrained Hessian": neg(Z^T K Z) at
// tau = 0 by the formula above; -1 when K or S is (numerically) singular, where the
// formula does not apply (e.g. unremoved rigid-body modes).

#include <memory>
#include <string>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/core/stop_token.h"
#include "memshell/solver/sparse_cholesky.h"

namespace memshell::solver {

struct KktOptions {
  /// Shift until the reduced Hessian is positive definite (minimisation).
  bool inertia_control = true;
  /// First nonzero shift, relative to max(1e-12, max_i |K_ii|) (dimensionless).
  double initial_shift = 1e-8;
  /// Factor between successive shifts.
  double shift_growth = 10.0;
  /// Shift attempts after tau = 0 before giving up.
  int max_shift_attempts = 40;
  /// A Schur complement eigenvalue with |s| <= tolerance * max|s| counts as zero.
  double singular_tolerance = 1e-12;
  /// The smallest shift tried, relative to max(1e-12, max_i |K_ii|) like initial_shift: the
  /// trust-region Newton's regularisation (newton.h); 0 = start at tau = 0.
  double minimum_shift = 0.0;
  /// Read before every factorisation of the shift search (throws Interrupted): one
  /// factorisation is the longest a stop waits for.
  StopToken stop;
};

struct KktSolution {
  bool ok = false;
  /// n free-dof step and m multiplier step.
  Eigen::VectorXd dx, dlambda;
  /// The shift tau (pN/nm) of the accepted factorisation; 0 is an exact Newton step.
  double shift = 0.0;
  /// neg(Z^T (K + tau I) Z) of the accepted factorisation (0 under inertia control).
  int reduced_negative = 0;
  /// Number of factorisations tried.
  int factorizations = 0;
  /// Wall time of factorisations and solves (s).
  double seconds = 0.0;
  /// Why it failed: "singular" (K or S singular, e.g. dependent constraints) or
  /// "indefinite" (no shift made the reduced Hessian positive definite).
  std::string failure;
};

/// Several right-hand sides of one bordered system, solved with one factorisation (the
/// bordered Newton of pseudo-arc-length continuation: the residual and dF/dp, arc_length.h).
struct KktColumns {
  bool ok = false;
  /// n x q free-dof and m x q multiplier solutions, column j for right-hand side j.
  Eigen::MatrixXd dx, dlambda;
  /// neg(Z^T K Z) of the factorised system (K and S nonsingular when ok).
  int reduced_negative = 0;
  /// ||J y + r|| / ||r|| of the returned solutions after iterative refinement.
  double relative_residual = 0.0;
  /// Wall time of the factorisation and solves (s).
  double seconds = 0.0;
  /// Why it failed: "singular" (K or S numerically singular) or a CHOLMOD failure.
  std::string failure;
};

struct ConstrainedInertia {
  /// neg(Z^T K Z), or -1 if it could not be determined (K or S singular).
  int negative = -1;
  Inertia hessian;  ///< inertia of K itself (from LDL^T)
  bool known() const { return negative >= 0; }
};

class KktSolver {
 public:
  /// Symbolic analyses of the pattern (LL^T now, LDL^T on first need).
  explicit KktSolver(const assembly::SparsePattern& pattern);
  ~KktSolver();

  /// Solve the bordered system above.
  /// @param[in] k_values  nnz values of K (pattern order)
  /// @param[in] c         n x m constraint gradients (m may be 0)
  /// @param[in] r_x       n residual of the free dofs (pN)
  /// @param[in] r_c       m constraint residuals
  KktSolution solve(const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                    const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_c,
                    const KktOptions& options);

  /// Root finding (no shift, no inertia control) for q right-hand sides at once:
  ///     [K C; C^T 0] [dx_j; dl_j] = -[r_x_j; r_c_j],   j = 0 .. q-1,
  /// with one factorisation of K (LL^T, or LDL^T if K is not positive definite) and one
  /// dense Schur complement, then up to two rounds of iterative refinement (the LDL^T has no
  /// pivoting). Fails ("singular") where K or S is numerically singular.
  /// @param[in] k_values  nnz values of K (pattern order)
  /// @param[in] c         n x m constraint gradients (m may be 0)
  /// @param[in] r_x       n x q free-dof right-hand sides (pN, or pN per parameter unit)
  /// @param[in] r_c       m x q constraint right-hand sides
  KktColumns solve_columns(const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                           const Eigen::MatrixXd& r_x, const Eigen::MatrixXd& r_c,
                           double singular_tolerance = 1e-12);

  /// Inertia of the constrained Hessian at tau = 0 (for converged states).
  ConstrainedInertia constrained_inertia(const Eigen::VectorXd& k_values,
                                         const Eigen::MatrixXd& c,
                                         double singular_tolerance = 1e-12);

 private:
  SparseCholesky& ldlt();
  const assembly::SparsePattern& pattern_;
  SparseCholesky llt_;
  std::unique_ptr<SparseCholesky> ldlt_;
  double last_shift_ = 0.0;  // start the next shift search near the last one (IPOPT)
};

}  // namespace memshell::solver
