#pragma once
// Stability of a converged continuation step: the smallest eigenpairs of the
// constrained Hessian (solver/eigen_analysis.h), and, between two steps whose inertia
// differs, the critical point located by re-solving inside the step and classified
// (solver/critical_points.h). run_case calls these; docs/stability.md has the story.
//
// The parameter of the location is the step's load factor t in [0, 1]: the scene is set
// to interpolate(previous, target, t) (run_case's ramp inside a step); the reported
// parameter is the continuation value p_{i-1} + t (p_i - p_{i-1}).

#include <optional>

#include <Eigen/Core>

#include "memshell/assembly/state.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/critical_points.h"
#include "memshell/solver/eigen_analysis.h"
#include "memshell/solver/newton.h"

namespace memshell::scene {

/// Eigen analysis of one converged state.
struct StateStability {
  solver::StabilitySample sample;  ///< parameter, eigenvalues, negative count
  solver::EigenResult pairs;       ///< empty (ok = false) when no eigenpairs were asked
  /// The negative count of the Hessian the eigenpairs come from (-1: not computed or
  /// unknown). sample.negative is the caller's (Newton's, at convergence). They differ when
  /// the problem changed in between: the previous-step stabilisation is re-referenced to the
  /// converged state after each load step, which drops its in-plane prestress from the
  /// Hessian, so a mode within that prestress's effect of zero changes sign.
  int negative_here = -1;
};

/// Assemble the Hessian at state (the scene as currently applied) and compute `count`
/// smallest eigenpairs (count = 0: none; the sample then carries the inertia only).
/// @param[in] parameter  stored in the sample (t or the continuation value)
/// @param[in] negative   the constrained inertia from Newton (-1 if unknown)
/// @param[in] stop       read inside the eigen analysis (throws Interrupted)
StateStability analyse_state(const assembly::Assembler& assembler, const assembly::State& state,
                             double parameter, int negative, int count,
                             const StopToken& stop = {});

/// analyse_state with the mesh gauge's rows (solver.update = "gauge"): the eigenpairs of the
/// Hessian of the Lagrangian (the rows' multipliers state.gauge with row scale kappa, the
/// gauge's frames as Newton left them) on the gauge manifold and the constraints' tangent
/// space (solver/bordered_eigen_analysis.h). negative_here is not computed (-1).
StateStability analyse_gauged_state(const assembly::Assembler& assembler,
                                    const assembly::MeshGauge& gauge, double kappa,
                                    const assembly::State& state, double parameter, int negative,
                                    int count, const StopToken& stop = {});

/// Extended residual [dE/du + C lambda; G - G0] at state for the scene as currently applied.
Eigen::VectorXd extended_residual(const assembly::Assembler& assembler,
                                  const assembly::State& state);

/// A critical point between two steps, located and classified.
struct StepCritical {
  double t = 0.0;           ///< load factor inside the step
  double eigenvalue = 0.0;  ///< crossing eigenvalue at the nearest sample (pN/nm)
  int index = 0;            ///< its index among the smallest eigenvalues
  solver::Classification classification;
  int samples = 0;          ///< re-solves spent on the location
  bool located = false;     ///< false: secant estimate between the two steps only
  /// The converged state nearest the critical point (at load factor state_t) and its mode
  /// (free dofs) with the mode's multipliers, for output and branch switching.
  assembly::State state;
  double state_t = 1.0;
  Eigen::VectorXd mode, mode_multipliers;
};

/// The stabilisation reference of the location's re-solves. Load stepping re-references
/// every step to the step's start (`step_start`, as its own ramp does). Arc length owns the
/// reference (solver/arc_length.h: the path's points are equilibria of the problem as it is
/// left), so its re-solves `keep` the reference they find, and so does the scene on return.
enum class CrossingReference { step_start, keep };

/// Locate (if `locate`) and classify the critical point between the step start (state
/// `start`, stability a at t = 0) and its end (stability b at t = 1, state `end`).
/// Re-solves from `start`; with `step_start` their stabilisation reference is start.x and
/// on return the scene's reference is end.x, with `keep` the reference is not touched. On
/// return the scene is at `to` again.
/// @param[in] count  eigenpairs per sample (>= index + 1 for the regula falsi)
StepCritical analyse_crossing(Scene& scene, solver::NewtonSolver& newton,
                              const SceneParameters& from, const SceneParameters& to,
                              const assembly::State& start, const StateStability& a,
                              const assembly::State& end, const StateStability& b, int count,
                              bool locate, CrossingReference reference);

/// Branch switching (continuation.branch_switch): the state x + U, U the free-dof mode as a
/// control-point field scaled to largest displacement `amplitude` (nm), re-solved by Newton
/// with inertia control on (minimisation, so it leaves the unstable branch if a stable
/// state is near); then, if that fails, x - U. The Newton options are restored on return.
struct BranchSwitch {
  bool converged = false;
  assembly::State state;       ///< the new state (if converged)
  solver::NewtonResult newton; ///< of the successful (or last) attempt
  double sign = 0.0;           ///< +1 or -1: the direction that converged
  int iterations = 0;          ///< Newton iterations of all attempts
};
BranchSwitch switch_branch(solver::NewtonSolver& newton, const assembly::State& state,
                           const Eigen::VectorXd& mode, double amplitude);

}  // namespace memshell::scene
