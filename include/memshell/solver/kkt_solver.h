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
// manner of IPOPT's inertia correction (Wächter & Biegler 2006, sec. 3.1, Algorithm IC).
//
// The shift search is built to cost about one factorisation per Newton step:
//  - it starts at the shift the last search ended with if that one was not raised within
//    its search, divided by shift_decrease if it was accepted at once (the shift decreases
//    only after a step that needed no raise), and times |r|/|r_last| when the residual
//    fell, so that tau = O(|F|) near a minimum keeps the convergence quadratic (Yamashita
//    & Fukushima 2001); below initial_shift it starts at tau = 0;
//  - a raise goes from 0 to initial_shift, then by first_shift_growth on the first raise of
//    a search that started at 0, by shift_growth otherwise;
//  - each attempt factorises K + tau I once: by the supernodal LL^T (if K + tau I is PD,
//    neg(K) = neg(S) = 0), or, where K + tau I was seen indefinite at a shift at least as
//    large (the tension of an area constraint keeps K indefinite from step to step) and
//    m > 0, directly by the symmetric indefinite LDL^T with pivoting (SparseLdlt, MUMPS),
//    whose inertia gives neg(K). After a failed LL^T the LDL^T follows at the same shift
//    and alone tries the larger shifts of that search.
// Without inertia control (root finding on unstable branches) the exact step at tau = 0 is
// taken whenever K and S are nonsingular.
//
// With LinearBackend::petsc (linear_backend.h) every factorisation is the distributed LDL^T
// (PetscLdlt), PD or not: its inertia decides where the serial path's LL^T succeeds or
// fails, so the shift search takes the same path; the Schur complement of the bordered
// constraints is formed on every process from the gathered solves, as here.
//
// What is reported as "negative eigenvalues of the constrained Hessian": neg(Z^T K Z) at
// tau = 0 by the formula above; -1 when K or S is (numerically) singular, where the
// formula does not apply (e.g. unremoved rigid-body modes).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/core/stop_token.h"
#include "memshell/solver/linear_backend.h"
#include "memshell/solver/sparse_cholesky.h"
#include "memshell/solver/symmetric_factorization.h"

namespace memshell::solver {

struct KktOptions {
  /// Shift until the reduced Hessian is positive definite (minimisation).
  bool inertia_control = true;
  /// First nonzero shift, relative to max(1e-12, max_i |K_ii|) (dimensionless).
  double initial_shift = 1e-8;
  /// Factor of a raise of a nonzero shift (IPOPT's kappa_w^+).
  double shift_growth = 8.0;
  /// Factor of the first raise in a search that started at tau = 0 (IPOPT's bar kappa_w^+).
  double first_shift_growth = 100.0;
  /// Divisor of the starting shift after a step whose shift needed no raise (IPOPT's
  /// 1 / kappa_w^-).
  double shift_decrease = 8.0;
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
  /// Why it failed: "singular" (K or S numerically singular) or a factorisation failure.
  std::string failure;
};

struct ConstrainedInertia {
  /// neg(Z^T K Z), or -1 if it could not be determined (K or S singular).
  int negative = -1;
  Inertia hessian;  ///< inertia of K itself (from LDL^T; (0, 0, n) when LL^T succeeds)
  bool known() const { return negative >= 0; }
};

class KktSolver {
 public:
  /// Symbolic analyses of the pattern (LL^T now, the indefinite LDL^T on first need).
  /// @param[in] embedded_constraints  the last p unknowns of the pattern are constraint rows
  ///   inside the matrix, K = [H J^T; J 0] (the mesh gauge, assembly/mesh_gauge.h): the
  ///   shift goes on H only, only the LDL^T is used, and the constrained inertia is
  ///   neg(Z^T H Z) = neg(K) - p - neg(S) (Haynsworth again, for J of full rank)
  /// @param[in] order  pivot order for the LDL^T (SparseLdlt), e.g. grouped_amd_order
  /// @param[in] backend  where the factorisations run (linear_backend.h)
  explicit KktSolver(const assembly::SparsePattern& pattern, int embedded_constraints = 0,
                     std::vector<int> order = {},
                     LinearBackend backend = LinearBackend::serial);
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
  /// dense Schur complement, then up to two rounds of iterative refinement (near a singular
  /// point). Fails ("singular") where K or S is numerically singular.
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
  SymmetricFactorization& ldlt();
  /// The starting shift of a search (header comment).
  double first_shift(double tau_floor, double tau_min, bool inertia_control,
                     double residual) const;
  /// Whether the LL^T is worth trying at tau: not if K + tau' I, tau' >= tau, was indefinite.
  bool try_llt_first(double tau) const;
  /// Records that K + tau I was (not) positive definite.
  void note_inertia(double tau, bool positive_definite);
  const assembly::SparsePattern& pattern_;
  int embedded_ = 0;
  std::vector<int> order_;
  LinearBackend backend_ = LinearBackend::serial;
  std::unique_ptr<SparseCholesky> llt_;  // null with embedded constraints and with petsc
  std::unique_ptr<SymmetricFactorization> ldlt_;
  double next_shift_ = 0.0;         // where the next shift search starts
  double last_residual_ = 0.0;      // |(r_x, r_c)| of the last solve
  double indefinite_shift_ = -1.0;  // largest tau with K + tau I seen indefinite; < 0: none
};

}  // namespace memshell::solver
