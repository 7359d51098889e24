#pragma once
// Critical-point location between two converged steps whose negative eigenvalue count
// differs (solver/critical_points.h): re-solves inside the step locate the crossing of the
// eigenvalue and classify it (scene::analyse_crossing); the record for summary.json and the
// log line follow. Both paths use it; each decides what to do with the result (load
// stepping may switch branch in place, arc length records folds where the path turns and
// switches branch at its next point).

#include <cstddef>
#include <optional>

#include "memshell/assembly/state.h"
#include "memshell/core/log.h"
#include "memshell/model/case.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

/// The two steps around a possible crossing.
struct CrossingSteps {
  std::size_t step = 0;          ///< the later step's index (for the log)
  std::size_t record_index = 0;  ///< index of its record in summary.json
  double p0 = 0.0, p1 = 0.0;     ///< parameters of the earlier and the later step
  const scene::SceneParameters* from = nullptr;  ///< the scene's numbers at p0
  const scene::SceneParameters* to = nullptr;    ///< at p1
  const assembly::State* start = nullptr;        ///< re-solves start here
  const scene::StateStability* a = nullptr;      ///< stability at p0
  const assembly::State* end = nullptr;          ///< the later step's state
  const scene::StateStability* b = nullptr;      ///< stability at p1
  scene::CrossingReference reference = scene::CrossingReference::step_start;
};

struct LocatedCrossing {
  scene::StepCritical located;
  output::CriticalPointRecord record;
};

/// Nothing if no eigenvalue crosses zero between a and b; else the located crossing.
std::optional<LocatedCrossing> locate_crossing(scene::Scene& scene, solver::NewtonSolver& newton,
                                               const model::Case& c, const CrossingSteps& steps,
                                               const Log& log);

}  // namespace memshell::driver
