#pragma once
// Adaptive load stepping: ramp a scalar parameter p from start to end, solving
// for equilibrium with Newton at each value. The step dp grows by `growth` after an easy
// step (Newton iterations <= easy_iterations), and is cut by `cutback` after a failed
// one, which is retried from the last converged state. If |dp| falls below min_step the
// ramp stops with the reason of the last Newton failure; `state` then holds the last
// converged state, ready for output or a
// restart (State is a plain value: checkpointing is copying it).
//
// Predictor: with `extrapolate`, the first Newton iterate at p_{k+1} is the secant
// extrapolation x_k + (dp_new / dp_old) (x_k - x_{k-1}) (multipliers likewise), which
// usually saves an iteration or two on smooth branches; otherwise x_k itself. The
// prediction is kept only if its residual at p_{k+1} is below that of x_k: the secant
// also extrapolates whatever drifted between the two states, e.g. the in-plane
// reparametrisation that the Helfrich energy does not see (a fluid membrane) and the
// previous-step stabilisation lets through, and pushed into stiff rim penalties that
// drift costs far more than the prediction saves (measured on the Piezo1 slope ramp:
// |F| = 1.1e7 at the predicted start against 1.8e4 at x_k; docs/theory/solver.md).
//
// The parameter acts on the problem only through set_parameter (the scene sets H0, a
// force, a fixed displacement through Assembler::set_fixed_value or a constraint target).
// Limit points are not passed here: that is pseudo-arc-length continuation.

#include <functional>
#include <string>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/solver/newton.h"

namespace memshell::solver {

/// The adaptive step control shared by load stepping (a step is |dp|) and pseudo-arc-length
/// continuation (a step is the scaled arc length ds, arc_length.h): grow by `growth` after a
/// step that took at most easy_iterations Newton iterations, cut by `cutback` after a failed
/// one, stop below min_step.
struct StepControl {
  double start = 0.0;
  double end = 1.0;
  /// First step (parameter units); the sign follows end - start.
  double initial_step = 0.1;
  double min_step = 1e-6;
  /// Largest step; 0 = |end - start|.
  double max_step = 0.0;
  double growth = 1.5;
  double cutback = 0.5;
  int easy_iterations = 4;
};

struct LoadSteppingOptions : StepControl {
  int max_steps = 10000;
  bool extrapolate = true;
  /// Solve at p = start first (equilibrate the initial state) and report it as a step.
  bool solve_at_start = true;
};

struct LoadStep {
  double parameter = 0.0;
  NewtonResult newton;
  /// Failed attempts (cut-backs) before this step converged.
  int cutbacks = 0;
};

struct LoadSteppingResult {
  bool completed = false;
  /// Reason of the last Newton failure when !completed.
  NewtonStatus failure = NewtonStatus::converged;
  std::string message;
  /// Parameter of the last converged state.
  double parameter = 0.0;
  std::vector<LoadStep> steps;
  int total_newton_iterations = 0;
  int failed_attempts = 0;
};

/// Called before each solve: set the problem to parameter p. The state is the predictor
/// (the callback may change it, e.g. move prescribed nodes).
using SetParameter = std::function<void(double p, assembly::State& state)>;
/// Called after each converged step (output, history rows, re-referencing).
using OnConverged = std::function<void(const LoadStep& step, assembly::State& state)>;

/// @param[in,out] state  initial guess in; last converged state out
LoadSteppingResult ramp_parameter(NewtonSolver& newton, assembly::State& state,
                                  const LoadSteppingOptions& options,
                                  const SetParameter& set_parameter,
                                  const OnConverged& on_converged = {}, const Log& log = {});

}  // namespace memshell::solver
