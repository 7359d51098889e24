#pragma once
// The continuation path of a run: which states the steps are and how each is solved. Two
// implementations: load stepping through the case's listed parameter values
// (load_stepping_path.h) and pseudo-arc-length continuation from the first to the last value
// (arc_length_path.h). run_case asks the path for one step at a time, checks its stability,
// lets the path locate the critical points between two steps, then records and writes it.

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/driver/relaxation.h"
#include "memshell/model/case_file.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

class StabilityCheck;

/// What the paths work on; everything outlives the path.
struct PathContext {
  const model::LoadedCase& loaded;
  const std::vector<model::Case>& step_cases;  ///< case_at_step of each listed value
  scene::Scene& scene;
  solver::NewtonSolver& newton;
  Relaxation& relaxation;
  const Log& log;
  const Log& newton_log;  ///< the solvers' own lines (debug level)
};

/// One converged step.
struct StepSolution {
  double parameter = 0.0;           ///< continuation parameter of the state
  solver::NewtonResult last;        ///< the last solve (energies, residual, inertia)
  int iterations = 0;               ///< Newton iterations of the whole step
  scene::SceneParameters target;    ///< the scene's numbers at `parameter`
  assembly::State start;            ///< the state the step started from
  RelaxationReport relaxation;      ///< the passes after the solve
  double series_time = 0.0;         ///< the step's time in result.pvd
  /// The path's own history columns (after the case's measures).
  std::vector<std::pair<std::string, double>> measures;
  std::optional<output::CriticalPointRecord> critical;  ///< found since the last step
};

/// A step that did not converge: the reason for the summary and the last residual.
class StepFailed : public std::runtime_error {
 public:
  StepFailed(const std::string& reason, double residual)
      : std::runtime_error(reason), residual_(residual) {}
  double residual() const { return residual_; }

 private:
  double residual_;
};

class Path {
 public:
  virtual ~Path() = default;
  /// Steps of the run (arc length: at most, the points of max_steps).
  virtual std::size_t total_steps() const = 0;
  /// The parameter shown while step i is being solved.
  virtual double parameter_shown(std::size_t i) const = 0;
  /// Continue a resumed run after `steps` converged steps (load stepping only).
  virtual void resume_after(std::size_t steps) = 0;
  /// Before step i is shown and solved (arc length: a branch switch asked for moves the
  /// state and the parameter there).
  virtual void begin_step(std::size_t i, assembly::State& state) {}
  /// Solve step i from `state` (the last converged step, or the start).
  /// @throws StepFailed
  virtual StepSolution solve(std::size_t i, assembly::State& state) = 0;
  /// After the stability of step i is known (`stability`, empty without solver.stability):
  /// the critical points since the last step into step.critical, the path's history
  /// columns into step.measures; load stepping may switch branch (state, step and
  /// stability then describe the new branch).
  virtual void after_stability(std::size_t i, assembly::State& state, StepSolution& step,
                               std::optional<scene::StateStability>& stability,
                               const std::optional<scene::StateStability>& previous,
                               std::size_t record_index, StabilityCheck& check) = 0;
  /// Whether step i is the last one.
  virtual bool last_step(std::size_t i) const = 0;
  /// Why a converged run ended before the end of the path ("" if it did not).
  virtual std::string end_note() const { return {}; }
};

}  // namespace memshell::driver
