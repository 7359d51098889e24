#pragma once
// The relaxation service: the passes that follow a converged step (load stepping) or point
// (arc length) until the problem stops changing under it. A pass changes the problem, then
// re-solves:
//  - the previous-step stabilisation (scene.h) is re-referenced to the converged state, which
//    removes its in-plane bias; it is relaxed once a pass starts in equilibrium of the
//    unstabilised problem to sqrt(solver.tolerance) (the stabilisation gradient vanishes at
//    its reference; energies are stationary, so their error is second order in that
//    residual), or after `stabilisation_passes` re-references;
//  - the multiplier fields of an augmented Lagrangian take one Uzawa update each: the local
//    area field, lambda <- lambda + K_a (J - 1), until max |J - 1| <= area_tolerance (the weak
//    form takes at least one update per step: its penalty alone can meet the tolerance while
//    lambda_a, the reported local tension, is still 0), and the augmented rims'
//    multipliers until their conditions are met (RimField::update); at most
//    `multiplier_updates` each.
// All pending changes go into the same pass; at most max(stabilisation_passes,
// multiplier_updates) passes per step, failed ones included.
//
// A pass whose re-solve fails is undone: the point, the reference and the multipliers are
// set back to those the point is in equilibrium with (a point that is re-referenced without a
// converged re-solve is off the path of the re-referenced problem: arc_length.h). Then the
// passes go on with less: no more re-references in this step, and half the multiplier step
// lambda <- lambda + damping K_a (J - 1) (doubled again after a converged pass, never above
// 1); the passes end when the damping falls below 1/64. Measured on
// cases/budding_snap_arc.toml where the neck closes: max |J - 1| jumps to 1e-4 in one
// corrector, and the full update leaves a residual the corrector cannot reduce at any step
// length down to 1/64.
//
// The re-solves are the path's (solver::RelaxationPasses): Newton at the step's parameter for
// load stepping, the corrector on the point's hyperplane for arc length, where a re-solve at
// fixed parameter is singular at a limit point. The loop of passes is here only.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/core/stop_token.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/arc_length.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

struct RelaxationLimits {
  /// Re-references of the previous-step stabilisation per step (0: none).
  int stabilisation_passes = 0;
  /// Uzawa updates per multiplier field and step.
  int multiplier_updates = 30;
  /// max |J - 1| that ends the local area updates (constraints.area_tolerance).
  double area_tolerance = 0.0;
  /// A pass that starts at this relative residual or below was in equilibrium already.
  double settled_residual = 0.0;
};

/// What the passes of one step did.
struct RelaxationReport {
  int passes = 0;           ///< converged passes
  int iterations = 0;       ///< their Newton (corrector) iterations
  int rereferences = 0;     ///< stabilisation re-references kept
  int area_updates = 0;     ///< local area Uzawa updates kept
  int rim_updates = 0;      ///< rim multiplier updates kept
  double area_error = 0.0;  ///< max |J - 1| at the end (local area)
  scene::Scene::RimConditionError rim_error;  ///< at the end (augmented rims)
  bool relaxed = true;      ///< false: a pass failed or the passes stopped still moving
  std::vector<std::string> notes;  ///< why not relaxed, one line each
  std::optional<solver::NewtonResult> last;  ///< the last converged pass
};

class Relaxation {
 public:
  /// scene must outlive this object. The stabilisation passes count only where the scene's
  /// stabilisation follows the steps (previous_step reference, modulus > 0).
  Relaxation(scene::Scene& scene, RelaxationLimits limits, Log log, StopToken stop);

  /// Passes per step at most; 0: nothing to relax.
  int max_passes() const;
  /// Whether the stabilisation is re-referenced between steps.
  bool stabilisation_follows_steps() const { return follows_; }

  /// Re-reference the stabilisation to state.x (the paths' re-references between steps go
  /// through here, so that a failed pass is undone to the right reference).
  void rereference(assembly::State& state);
  /// The stabilisation referenced to x, the state left as it is (a resumed run's state
  /// carries its own reference configuration).
  void set_reference(const Eigen::MatrixX3d& x);

  /// The passes of step `step` at the converged state, re-solved by `passes`.
  /// @param[in,out] state  converged in; the last converged pass out
  RelaxationReport relax(std::size_t step, assembly::State& state,
                         const solver::RelaxationPasses& passes);

  /// The re-solves at fixed parameter with `newton` (load stepping).
  static solver::RelaxationPasses fixed_parameter(solver::NewtonSolver& newton);

  /// The hook of solver::ArcLengthContinuation: relax() of step *step, its report kept in
  /// last_report(). Empty when there is nothing to relax.
  solver::ArcRelaxation arc_length_hook(const std::size_t* step);
  const RelaxationReport& last_report() const { return last_; }

 private:
  struct Pass {
    bool stabilisation = false, area = false, rims = false;
    bool any() const { return stabilisation || area || rims; }
  };
  struct StepState;  // per-step counters (relaxation.cpp)
  Pass pending(const StepState& st, const RelaxationReport& r, int pass) const;
  void apply(const Pass& now, StepState& st, RelaxationReport& r, assembly::State& s);
  void undo(const Pass& now, StepState& st, RelaxationReport& r, assembly::State& s);
  void measure(std::size_t step, RelaxationReport& r, const assembly::State& s) const;
  void finish(std::size_t step, const StepState& st, RelaxationReport& r,
              const assembly::State& s) const;
  void rereference_in_place(assembly::State& state);

  scene::Scene& scene_;
  RelaxationLimits limits_;
  Log log_;
  StopToken stop_;
  bool follows_ = false;
  /// The configurations of the last two re-references (unset: the initial state.X).
  std::optional<Eigen::MatrixX3d> reference_, previous_reference_;
  RelaxationReport last_;
};

}  // namespace memshell::driver
