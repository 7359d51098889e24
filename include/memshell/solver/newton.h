#pragma once
// Newton's method with the exact tangent on an assembled problem.
// Unknowns: the free dofs u and the multipliers lambda of the global
// constraints. Residual
//     F(u, lambda) = [ dE/du + C lambda ;  G(u) - G0 ]      (pN ; constraint units)
// and the Newton step solves the bordered system of KktSolver (with inertia control, so
// that minimisation descends).
//
// Convergence (documented reference norm): ||F||_2 <= tolerance * F_ref, where
// F_ref = max(||F(x_start)||_2, residual_scale, force_scale(x_start)): the residual at the
// start of this solve (for a load step: the out-of-balance force of the increment), a
// load scale the caller knows (e.g. the norm of the external forces), or the internal
// force scale sqrt(sum_e |g_e|^2) of the element forces before they cancel
// (SystemValues::force_scale), whichever is largest. The last one matters when the start
// is already (nearly) in equilibrium: then ||F(x_start)|| is round-off and a tolerance
// relative to it could never be met. Also
// converged: ||F|| <= absolute_tolerance, or a step ||alpha du||_inf <= step_tolerance *
// max(1 nm, ||x||_inf) with ||F|| <= sqrt(tolerance) * F_ref (stagnation at round-off).
//
// Globalisation: backtracking (Armijo) line search on a merit function:
//  - no constraints: the energy E (allowance 10 eps |E|); where the predicted decrease
//    is below energy_resolution (E no longer resolves the step, near convergence) a
//    step is also accepted on a sufficient decrease of ||F||;
//  - with constraints (minimisation, inertia control on): the augmented Lagrangian
//    phi = E + lambda^T c + rho/2 |c|^2 (c = G - G0) along (du, dlambda), with rho raised
//    just enough that the Newton step descends (Nocedal & Wright 2006, sec. 18.3); the same
//    energy_resolution fallback to ||F||. Measured: cases/vesicle_reduced_volume.toml step 1
//    from 44 iterations (with the residual norm as merit, alpha ~ 0.03 throughout) to
//    see docs/solver.md;
//  - root finding without inertia control: the residual norm ||F|| (decrease by a factor
//    1 - c alpha).
// Non-finite trial states are backtracked like any rejected trial.
// Or (options.trust_region) a Levenberg-Marquardt trust region on the same merit functions:
// the step of (K + tau I) d = -r is kept if the merit falls by more than 1e-4 of the
// quadratic model's prediction 1/2 (-D + tau |d|^2) (D the merit's slope along d); tau
// grows 4x after a poor or rejected step and shrinks 4x after a good one, back to the exact
// Newton step (tau = 0), so the convergence near the solution stays quadratic.
//
// Failure: a NewtonStatus reason and message; the state passed in is then restored (it is
// the last converged state of a continuation), and the last finite iterate is kept in
// NewtonResult::last_iterate for diagnostics. No NaN ever reaches the returned state.
//
// Logging (memshell::Log, info level) one line per iteration: iteration, residual,
// relative residual, energy, step length alpha, step norm, shift, linear-solve time,
// factorisations of that step's shift search.
//
// Subspace passes (set_subspace; docs/solver.md "Normal-only updates on closed surfaces"):
// solve() then runs Newton in u = u0 + N s, N a ReducedBasis refreshed at the start of
// every pass (e.g. the unit normals of that state) and frozen within the pass, so the
// reduced problem has the exact Hessian N^T K N and converges quadratically. Residual
// tested: ||[N^T F_x ; F_c]||. Passes repeat from the converged state until a pass starts
// with relative residual <= sqrt(tolerance) (or needs no iteration), the rule of the
// stabilisation passes (driver/relaxation.cpp); at most SubspaceUpdate::max_passes, after which the
// last converged pass is returned with a note in NewtonResult::message.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "memshell/assembly/assembler.h"
#include "memshell/assembly/mesh_gauge.h"
#include "memshell/core/log.h"
#include "memshell/core/stop_token.h"
#include "memshell/solver/kkt_solver.h"
#include "memshell/solver/reduced_basis.h"

namespace memshell::solver {

enum class NewtonStatus {
  converged,
  max_iterations,
  diverged,
  singular,
  nan_detected,
  line_search_failed
};
const char* to_string(NewtonStatus s);

struct NewtonOptions {
  /// Relative residual tolerance (see the header comment for the reference norm).
  double tolerance = 1e-10;
  /// Absolute residual tolerance (pN); 0 = off.
  double absolute_tolerance = 0.0;
  /// Load scale for the reference norm (pN); 0 = the initial residual only.
  double residual_scale = 0.0;
  /// Relative step size for the stagnation test.
  double step_tolerance = 1e-13;
  int max_iterations = 50;
  /// ||F|| > divergence_factor * F_ref (or a non-finite state) means diverged.
  double divergence_factor = 1e8;
  bool line_search = true;
  /// Armijo constant c and backtracking factor.
  double armijo = 1e-4;
  double backtrack = 0.5;
  /// Energy changes below energy_resolution * (1 pN nm + |E|) are not trusted: when the
  /// predicted decrease is that small, a step is also accepted if ||F|| decreases.
  double energy_resolution = 1e-10;
  /// Smallest step length alpha before line_search_failed.
  double min_step_length = 1e-10;
  /// Cap on ||du||_inf per iteration (nm); 0 = none.
  double max_step_norm = 0.0;
  /// Trust-region globalisation instead of the line search (Levenberg-Marquardt: the step
  /// of K + tau I with tau adapted by the ratio of actual to predicted merit decrease;
  /// newton.cpp). A rejected step counts as an iteration and leaves the state unchanged.
  bool trust_region = false;
  /// Give up (line_search_failed) when tau exceeds this times max |K_ii|.
  double trust_region_max_shift = 1e6;
  KktOptions linear;
  /// Where the plain Newton step's and the arc-length corrector's factorisations run
  /// (linear_backend.h); read when the solver is made. The subspace passes and the mesh
  /// gauge's bordered system stay serial.
  LinearBackend backend = LinearBackend::serial;
  /// Row scale kappa of the mesh gauge (pN/nm; set_gauge); 0 = the mean |K_ii| of the
  /// first assembled Hessian. It conditions the system only: the answer does not depend on it.
  double gauge_scale = 0.0;
  /// Compute the constrained-Hessian inertia at the converged state (one LDL^T at most).
  bool compute_inertia = true;  /// Read at the top of every iteration and before every line-search trial: a stop throws
  /// Interrupted and leaves the state passed to solve() as it was.
  StopToken stop;
};

struct NewtonIteration;
/// Called after every iterate (progress display); may be empty.
using NewtonObserver = std::function<void(const NewtonIteration&)>;

/// One row of the Newton history: iterate k and the step that produced it.
struct NewtonIteration {
  int iteration = 0;
  double residual = 0.0;           ///< ||F||_2 at iterate k
  double relative_residual = 0.0;  ///< residual / F_ref
  double energy = 0.0;             ///< E (pN nm) at iterate k
  double step_length = 0.0;        ///< alpha of the step into iterate k (0 for k = 0)
  double step_norm = 0.0;          ///< ||alpha du||_inf (nm)
  double shift = 0.0;              ///< Hessian shift tau of that step (pN/nm)
  double linear_seconds = 0.0;     ///< factorisation + solve time of that step
  int factorizations = 0;          ///< factorisations of that step's shift search
  int line_search_trials = 0;
};

struct NewtonResult {
  NewtonStatus status = NewtonStatus::max_iterations;
  std::string message;
  int iterations = 0;
  double residual = 0.0;
  double relative_residual = 0.0;
  double reference_residual = 0.0;
  std::vector<NewtonIteration> history;
  /// Inertia of the constrained Hessian at the converged state (if computed).
  ConstrainedInertia inertia;
  /// Energies and constraint values at the returned state.
  assembly::EnergyReport energy;
  Eigen::VectorXd constraint_values;
  /// The last finite iterate (equals the returned state when converged).
  assembly::State last_iterate;
  /// Subspace passes run (0 without set_subspace).
  int passes = 0;
  /// Subspace passes: ||F|| over all free dofs at the returned state (pN), i.e. with the
  /// component outside the subspace (tangential) that the passes do not drive to zero.
  double full_residual = 0.0;
  bool converged() const { return status == NewtonStatus::converged; }
};

/// Newton restricted to a subspace re-chosen per pass (header comment).
struct SubspaceUpdate {
  std::shared_ptr<ReducedBasis> basis;
  /// Sets the directions of basis at the state where a pass starts (x with fixed values).
  std::function<void(const assembly::State&, ReducedBasis&)> refresh;
  /// Passes per solve at most.
  int max_passes = 50;
};

class NewtonSolver {
 public:
  /// The assembler must outlive the solver; its pattern is analysed once here.
  explicit NewtonSolver(const assembly::Assembler& assembler, NewtonOptions options = {},
                        Log log = {});

  /// Solve for equilibrium starting from state (fixed values are applied first).
  /// @param[in,out] state  converged state on success; unchanged on failure
  NewtonResult solve(assembly::State& state);

  /// ||F|| (pN; the norm the solver tests without a subspace: all free dofs) at state s
  /// with fixed values applied, e.g. to compare two starting points. Non-finite if the
  /// state is.
  double residual_norm(const assembly::State& s);

  const NewtonOptions& options() const { return options_; }
  void set_options(const NewtonOptions& o) { options_ = o; }
  /// Progress hook: called with every history row as it is made.
  void set_observer(NewtonObserver observer) { observer_ = std::move(observer); }
  const assembly::Assembler& assembler() const { return assembler_; }
  /// Newton in subspace passes from now on (basis built on this assembler, once per mesh;
  /// its reduced pattern is analysed here). An empty basis switches back to full updates.
  void set_subspace(SubspaceUpdate update);
  bool has_subspace() const { return subspace_.basis != nullptr; }
  /// Newton on the Lagrangian with the mesh gauge's rows (assembly/mesh_gauge.h) from now
  /// on: unknowns (u, lambda, eta); the bordered matrix [K J^T; J 0] is factorised by the
  /// LDL^T (KktSolver with embedded constraints, in a pivot order that keeps each control
  /// point's dofs and rows together), so the steps and the constrained inertia are exact.
  /// Not with a subspace. The gauge must outlive the solver; null switches it off.
  void set_gauge(assembly::MeshGauge* gauge);
  bool has_gauge() const { return gauge_ != nullptr; }
  const assembly::MeshGauge* gauge() const { return gauge_; }
  /// The gauge rows' scale kappa in use (0 before the first solve with a gauge).
  double gauge_scale() const { return gauge_scale_; }

 private:
  struct Residual {
    Eigen::VectorXd r_x, r_c;
    Eigen::VectorXd r_g;  ///< the gauge rows c (with a gauge)
    Eigen::VectorXd r_s;  ///< N^T r_x (subspace passes only)
    double norm = 0.0;    ///< the tested norm (reduced with a subspace)
    double full_norm = 0.0;
  };
  /// The gauge's values at a state: rows c and their Jacobian.
  struct GaugeValues {
    Eigen::VectorXd c, jacobian;
  };
  Residual residual(const assembly::State& s, const assembly::SystemValues& v,
                    const GaugeValues* g = nullptr) const;
  /// Assembly at s, with the gauge's rows (and, with the Hessian, its eta-weighted Hessian
  /// added to v.hessian) when there is a gauge; gauge_jacobian = false evaluates c only.
  void assemble_at(const assembly::State& s, const assembly::AssemblyRequest& request,
                   bool gauge_jacobian, assembly::SystemValues& v, GaugeValues& g);

  /// One Newton solve (in the current subspace if there is one).
  NewtonResult solve_pass(assembly::State& state);

  /// The globalisation's state over one solve (newton_line_search.cpp).
  struct Globalisation {
    double penalty = 0.0;  ///< rho of the augmented-Lagrangian merit (constraints only)
    /// Trust region (options.trust_region): the regularisation of K, relative to max |K_ii|
    /// (KktOptions::minimum_shift; 0 = the Newton step), and its growth factor.
    double tr_shift = 0.0, tr_nu = 4.0;
  };
  /// A Newton step as the line search or the trust region judged it.
  struct StepOutcome {
    enum class Kind { accepted, rejected, failed } kind = Kind::failed;
    assembly::State trial;  ///< accepted: the new iterate
    double alpha = 0.0;     ///< the step length taken
    int trials = 0;         ///< merit evaluations
    NewtonStatus status = NewtonStatus::line_search_failed;  ///< failed: why
    std::string message;
  };
  struct Merit;  ///< the merit function along one step
  /// Judges the Newton step (dx, dlambda, deta) x scale from `current` at values_.
  StepOutcome judge_step(const Residual& r, const KktSolution& step,
                         const Eigen::VectorXd& deta, double scale, double ref, int it,
                         const assembly::State& current, Globalisation& g);
  StepOutcome trust_region_step(Merit& merit, double ref, int it, Globalisation& g);
  StepOutcome backtracking_step(Merit& merit, int it);
  /// N^T K N and N^T C of values_ into reduced_hessian_ / reduced_constraints_.
  void reduce_system();

  const assembly::Assembler& assembler_;
  NewtonOptions options_;
  Log log_;
  NewtonObserver observer_;
  KktSolver kkt_;
  assembly::SystemValues values_, trial_;
  SubspaceUpdate subspace_;
  std::unique_ptr<KktSolver> reduced_kkt_;
  Eigen::VectorXd reduced_hessian_;
  Eigen::MatrixXd reduced_constraints_;
  assembly::MeshGauge* gauge_ = nullptr;
  double gauge_scale_ = 0.0;  ///< kappa of the gauge rows (pN/nm), fixed at the first solve
  std::unique_ptr<KktSolver> bordered_kkt_;  ///< the bordered gauge system (exact inertia)
  Eigen::VectorXd bordered_values_;
  /// The Newton step at values_ (in the subspace, with the gauge's rows, or plain); the
  /// gauge multipliers' step in deta.
  KktSolution newton_step(const Residual& r, const KktOptions& linear, Eigen::VectorXd& deta);
  /// The constrained inertia at values_ (of the reduced problem with a subspace).
  ConstrainedInertia converged_inertia();
  /// The bordered matrix's values and constraint columns at values_ / gauge_values_.
  void bordered_system(Eigen::MatrixXd& c_ext);
  GaugeValues gauge_values_, gauge_trial_;
};

}  // namespace memshell::solver
