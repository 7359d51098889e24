#pragma once
// The set-up of a run, before its first step: the mesh (with the checks that need it), the
// cases of the listed steps, the scene and its solvers (Newton, the relaxation service),
// and the path.

#include <memory>
#include <vector>

#include "memshell/core/log.h"
#include "memshell/driver/path.h"
#include "memshell/driver/relaxation.h"
#include "memshell/driver/run_case.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/model/case_file.h"
#include "memshell/output/run_writer.h"
#include "memshell/scene/scene.h"
#include "memshell/assembly/mesh_gauge.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {

/// The control mesh of the case; its topology into summary.mesh, the mesh checks' warnings
/// to the log. @throws InputError  a check failed, or the resource estimate is over budget
mesh::TriangleMesh prepare_mesh(const model::Case& c, const RunSettings& settings,
                                const Log& log, output::RunSummary& summary);

/// case_at_step of each listed value.
std::vector<model::Case> step_cases(const model::LoadedCase& loaded);

bool is_arc_length(const model::Case& c);

/// The scene and what solves it; members point at each other, so it is not moved once the
/// path refers to it.
struct Solvers {
  std::unique_ptr<scene::Scene> scene;
  Log newton_log;  ///< Newton's per-iteration lines, at the debug level
  /// The mesh gauge of solver.update = "gauge" (before newton, which refers to it).
  std::unique_ptr<assembly::MeshGauge> gauge;
  std::unique_ptr<solver::NewtonSolver> newton;
  std::unique_ptr<Relaxation> relaxation;
};

/// The scene of the first step (active terms and dofs into the summary) and its solvers.
Solvers make_solvers(const model::LoadedCase& loaded, const std::vector<model::Case>& cases,
                     const mesh::TriangleMesh& mesh, const RunSettings& settings,
                     const Log& log, output::RunSummary& summary);

/// Load stepping or arc length, as the case asks.
std::unique_ptr<Path> make_path(const model::LoadedCase& loaded,
                                const std::vector<model::Case>& cases, Solvers& solvers,
                                const Log& log);

}  // namespace memshell::driver
