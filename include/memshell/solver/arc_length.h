#pragma once
// Pseudo-arc-length continuation in one scalar parameter p (Keller
// 1977, "Numerical solution of bifurcation and nonlinear eigenvalue problems"; the bordering
// algorithm of Keller 1983 / Allgower & Georg 2003, sec. 10.3): follow the equilibrium path
// F(u, lambda; p) = 0 through limit points, where p turns back and load stepping in p
// fails or jumps to another branch.
//
// Unknowns y = (u, lambda, p): the free dofs u (nm), the multipliers lambda and p. Residual
// F = [dE/du + C lambda ; G - G0] as in NewtonSolver, at the problem that set_parameter(p)
// makes (the same callback as ramp_parameter). The path is parametrised by the *scaled*
// arc length s (parameter units):
//     ds^2 = |du|^2 / theta^2 + dp^2,        theta (nm per parameter unit),
// so that a step of s moves p by about s where u hardly moves and u by about theta s where
// p hardly moves (at a limit point). lambda is left out of the metric (other units). Each
// step from the converged point (u_k, p_k) with unit tangent t = (t_u, t_p) (in that
// metric) predicts y_k + ds t and corrects with Newton on the extended system
//     F(u, lambda; p) = 0,
//     N(u, p) = t_u^T (u - u_k) / theta^2 + t_p (p - p_k) - ds = 0
// (Keller's pseudo-arc-length equation; times theta^2 it is t_u^T (u - u_k) + theta^2 t_p
// (p - p_k) - theta^2 ds). Its Jacobian is J = [K C; C^T 0] bordered by the column F_p =
// dF/dp and the row (t_u^T / theta^2, 0, t_p). Bordering: with one factorisation of J and
// two right-hand sides (KktSolver::solve_columns)
//     J a = -F,   J b = -F_p,   dp = -(N + t_u^T a_u / theta^2) / (t_u^T b_u / theta^2 + t_p),
//     dy = a + dp b.
// The bordered system is regular at a limit point (J singular, F_p not in its range) even
// though J is; bordering needs J itself nonsingular, which holds at every computed point
// except an exact hit of the limit point (measure zero; a hit is reported as "singular" and
// the step is cut back, which moves the next point off it). The denominator vanishing means
// the extended system is singular (a bifurcation point, or a tangent orthogonal to the
// path): failure reason "bordered system singular".
//
// dF/dp: central difference (F(p + h) - F(p - h)) / 2h of the residual at fixed u,
// h = parameter_step (default 1e-6 max(|start|, |end|, |end - start|)). The scene's
// parameters (loads, tension, H0, kB, targets, prescribed values) enter F linearly, so the
// difference is exact up to rounding, eps |F| / h ~ 1e-10 of |F_p|; for a nonlinear
// dependence its error is h^2 |F_ppp| / 6. Either way only the Jacobian is approximate: the
// corrector converges to the exact solution (F itself is exact), an error e in F_p only
// makes the convergence linear with rate ~e (e <~ 1e-8 here: quadratic in practice).
//
// No inertia control: the corrector is root finding (after a limit point the path is
// unstable, the reduced Hessian has a negative eigenvalue). Newton steps are damped only
// by backtracking on ||F|| (halving, down to 1/64); no sufficient decrease means the step
// failed. The predictor lies on the hyperplane N = 0 and N is linear in (u, p), so every
// (damped) Newton step keeps N = 0 to rounding.
//
// Tangent: at the start, the bordered tangent solve J b = -F_p (t ~ (b_u, 1), oriented
// towards end); later the secant through the last two converged points (oriented by
// construction: it is the step just taken). theta: options.scale, or |du/dp|_2 = |b_u| at
// the start (so that the first step splits its length equally between u and p), 1 nm if that
// is zero. A limit point lies between two points whose tangents have t_p of opposite signs.
//
// Adaptive ds: grown by `growth` after a step that needed <= easy_iterations corrector
// iterations, cut by `cutback` after a failed one (retried from the last converged point);
// below min_step the run stops (completed = false) with the last converged point in
// `state`. When the predictor would pass p = end, the last point is solved at exactly
// p = end (the bordered row becomes dp = 0: Newton at fixed p from the point predicted along
// the tangent); if that fails the step is cut back like any failure.
//
// Relaxation passes (ArcRelaxation: e.g. the previous-step stabilisation, which moves the
// equilibrium slightly when its reference is reset, or the Uzawa updates of a multiplier
// field, lambda <- lambda + K_a (J - 1), that an augmented Lagrangian imposes J = 1 with):
// after a point converges, relax.relax(state, passes) runs the caller's passes; each pass
// changes the problem and calls passes.solve(state), which corrects the point again on the
// *same* hyperplane N = 0. The loop of passes (what is pending, how many, what a failed pass
// does) is the caller's: this object only supplies the re-solve. Keeping the arc-length
// equation, not p, fixed in these re-solves keeps them well posed at a limit point, where a
// solve at fixed p is singular. The start point gets the same passes at fixed p = start (a
// regular point: the path starts there).
//
// Invariant: every point handed back is an equilibrium (to tolerance) of the problem as it
// is left, reference and multiplier fields included; the caller must not change the problem
// behind this object's back. Why: the path is continued from that point (hyperplane, secant,
// the next predictor). A point that is re-referenced without a converged re-solve is not on
// the path of the re-referenced problem, and every corrector from it must first do that
// re-solve. Measured (the pear case of docs/stability.md with a pole force, level 2):
// re-referencing the start point, solved in one Newton solve from a mesh relaxed at another
// H0, left |F| = 5.6e-3 pN (1.4e-4 relative) along soft in-plane modes; the corrector's full
// steps (|du| = 1.5 nm, dp = -0.017) were all cut to 1/64 and no step down to ds = 6e-6
// converged in 60 iterations, while the un-re-referenced start converged in 3 to 5. So a
// pass that fails restores the state *and* the problem it was in equilibrium with: the
// caller's loop sets the point back, takes its change of the problem back, then calls
// passes.restore(state) (the parameter back at the point's).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/solver/load_stepping.h"
#include "memshell/solver/newton.h"

namespace memshell::solver {

/// StepControl (load_stepping.h) with steps of the scaled arc length ds (parameter units; see
/// the header comment); the path starts at p = start (solved there first) and ends at p = end.
struct ArcLengthOptions : StepControl {
  /// Converged points after the start before the run stops (done(); completed = false).
  int max_steps = 1000;
  /// theta (nm per parameter unit); 0 = |du/dp| at the start.
  double scale = 0.0;
  /// h of the central difference for dF/dp (parameter units); 0 = the default above.
  double parameter_step = 0.0;
};

/// One converged point of the path.
struct ArcLengthPoint {
  double parameter = 0.0;
  /// Scaled arc length from the start (parameter units) and the step that reached it.
  double arc_length = 0.0;
  double step = 0.0;
  /// dp/ds of the secant (or start tangent) that arrives here, in [-1, 1]; a sign change
  /// between two points is a limit point.
  double tangent_parameter = 0.0;
  /// Energies, residual, iterations (corrector iterations of all passes), inertia at the
  /// point (status converged). For the start point: NewtonSolver's result.
  NewtonResult newton;
  int cutbacks = 0;
  /// Relaxation passes run (converged ones), and false if they stopped still moving or a
  /// pass failed (then `relax_note` says which; RelaxedPoint).
  int passes = 0;
  bool relaxed = true;
  std::string relax_note;
  /// The end point, solved at exactly p = end.
  bool at_end = false;
};

struct ArcLengthResult {
  bool completed = false;
  /// Why it stopped when !completed (a corrector failure, max_steps, or min_step).
  std::string message;
  double parameter = 0.0;
  std::vector<ArcLengthPoint> points;
  /// Number of sign changes of dp/ds along the path (limit points passed).
  int limit_points = 0;
  int total_iterations = 0;
  int failed_attempts = 0;
  double scale = 0.0;  ///< theta used (nm per parameter unit)
};

/// One re-solve of a relaxation pass (RelaxationPasses::solve).
struct PassSolve {
  bool converged = false;
  /// Energies, residual, iterations and inertia of the re-solved point (or the failure).
  NewtonResult result;
  /// Relative residual where the re-solve started (a pass that starts in equilibrium to
  /// sqrt(tolerance) had nothing left to relax).
  double start_relative = 0.0;
};

/// The re-solves a relaxation loop runs its passes with: at fixed parameter (load stepping)
/// or on an arc-length point's hyperplane.
struct RelaxationPasses {
  /// Correct `state` again for the problem as it now is. On failure `state` holds the last
  /// iterate (the loop restores its point).
  std::function<PassSolve(assembly::State& state)> solve;
  /// After a failed solve, once the loop has restored the point and taken its change of the
  /// problem back: the problem at the point's parameter again.
  std::function<void(assembly::State& state)> restore;
};

/// What the relaxation of one point did.
struct RelaxedPoint {
  int passes = 0;      ///< converged passes
  int iterations = 0;  ///< their iterations
  /// False if the passes stopped still moving or a pass failed (`note` says why).
  bool relaxed = true;
  std::string note;
  std::optional<NewtonResult> last;  ///< the last converged pass
};

/// The relaxation passes of each point (header comment); empty = none.
struct ArcRelaxation {
  std::function<RelaxedPoint(assembly::State& state, const RelaxationPasses& passes)> relax;
  /// Take the secant (the next tangent and dp/ds) from the last point to the corrected point
  /// *before* this point's passes, not after: both ends then lie on the path of one problem
  /// (the one the last point is an equilibrium of), while the passes change the problem and
  /// move the point along the hyperplane by their drift. Where the path is steep in u (dp/ds
  /// small) that drift can flip the sign of dp/ds: a false limit point (docs/tutorials/budding.md,
  /// "The snap-through by arc length": stable on both sides, a 0.3 pN nm gap between the two
  /// "branches").
  bool secant_before_passes = false;
  explicit operator bool() const { return static_cast<bool>(relax); }
};
/// Called after each converged point (output, re-referencing for the next step).
using OnArcPoint = std::function<void(const ArcLengthPoint& point, assembly::State& state)>;

class ArcLengthCorrector;

/// The continuation one point at a time (a run loop that writes each point as a step):
///     ArcLengthContinuation arc(newton, options, set_parameter, relax, log);
///     arc.start(state, point);             // p = start
///     while (!arc.finished()) arc.next(state, point);   // false: gave up, see message()
/// Between calls the caller may change the problem in ways that keep the equilibrium (e.g.
/// re-reference the stabilisation to the converged state, as after a load step).
class ArcLengthContinuation {
 public:
  /// newton (and the callbacks) must outlive this object; tolerances, iteration limits and
  /// the residual scale are newton.options().
  ArcLengthContinuation(NewtonSolver& newton, ArcLengthOptions options,
                        SetParameter set_parameter, ArcRelaxation relax = {}, Log log = {});
  ~ArcLengthContinuation();
  ArcLengthContinuation(const ArcLengthContinuation&) = delete;
  ArcLengthContinuation& operator=(const ArcLengthContinuation&) = delete;

  /// Solve at p = start with newton (inertia control as configured) and set up the start
  /// tangent. @param[in,out] state  initial guess in, the start point out
  /// @return false if no equilibrium was found at the start (message())
  bool start(assembly::State& state, ArcLengthPoint& point);
  /// The next converged point, after cut-backs if needed.
  /// @param[in,out] state  the last converged point in (as returned, possibly re-referenced),
  ///                       the new point out; unchanged on failure
  /// @return false when the run gives up (step below min_step) or is done(): message()
  bool next(assembly::State& state, ArcLengthPoint& point);
  /// Branch switching at a bifurcation (Keller 1977; Seydel 2010, ch. 5, "branch switching"): make
  /// (state, parameter) the last converged point and leave it along the critical mode,
  /// tangent (theta phi / |phi|, 0) with phi = `mode` (free dofs) and the multipliers'
  /// tangent theta nu / |phi| (nu = `mode_multipliers`, empty = 0). The next() corrector then
  /// solves on the hyperplane phi^T (u - u_c) = theta |phi| ds: the branch through the
  /// critical point that the mode points along. Why it does not fall back onto the primary
  /// branch: at a symmetry-breaking bifurcation the primary branch is symmetric, the mode is
  /// not, so phi^T (u - u_c) stays ~0 along the primary branch and it never meets the
  /// hyperplane. (At the critical point itself the bordered system is singular: the primary
  /// tangent lies in that hyperplane; at distance ds it is regular, with a condition number
  /// ~ 1/ds^2, so ds should be a small fraction of the mesh size, not a tiny number.)
  /// `state` must be an equilibrium at `parameter` of the problem as it is (reference
  /// included): a re-solve near the located critical point, or a converged point. The
  /// secant of the following steps and the limit-point count restart from it.
  /// @param[in] step  ds of the first step on the new branch (capped by max_step)
  void switch_branch(const assembly::State& state, double parameter, const Eigen::VectorXd& mode,
                     const Eigen::VectorXd& mode_multipliers, double step);
  /// True once the point at exactly p = end is reached.
  bool finished() const { return finished_; }
  /// True when no further point will be computed: finished, or max_steps points after the
  /// start (a normal end of the path segment asked for; message() says which).
  bool done() const { return finished_ || count_ >= o_.max_steps; }
  const std::string& message() const { return message_; }
  double parameter() const { return p_k_; }
  /// theta used (nm per parameter unit); set by start().
  double scale() const { return theta_; }
  int limit_points() const { return limit_points_; }
  int failed_attempts() const { return failed_attempts_; }
  int points() const { return count_; }

 private:
  NewtonSolver& newton_;
  ArcLengthOptions o_;
  SetParameter set_;
  ArcRelaxation relax_;
  Log log_;
  std::unique_ptr<ArcLengthCorrector> corrector_;
  Eigen::VectorXd u_k_, tu_, tl_;  // last point's free dofs, tangent (u and multipliers)
  double p_k_ = 0.0, tp_ = 0.0, theta_ = 1.0, ds_ = 0.0, s_total_ = 0.0;
  int count_ = 0, limit_points_ = 0, failed_attempts_ = 0;
  bool finished_ = false;
  std::string message_;
};

/// Follow the path from p = start to p = end in one call (ArcLengthContinuation in a loop).
/// @param[in,out] state  initial guess in; last converged point out (p = result.parameter,
///                       the problem left set to that parameter)
ArcLengthResult continue_arc_length(NewtonSolver& newton, assembly::State& state,
                                    const ArcLengthOptions& options,
                                    const SetParameter& set_parameter,
                                    const OnArcPoint& on_point = {},
                                    const ArcRelaxation& relax = {}, const Log& log = {});

}  // namespace memshell::solver
