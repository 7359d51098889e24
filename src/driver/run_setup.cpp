// The set-up of a run (run_setup.h).
#include "memshell/driver/run_setup.h"

#include <cmath>

#include "memshell/driver/arc_length_path.h"
#include "memshell/driver/load_stepping_path.h"
#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/io/self_intersections.h"
#include "memshell/mesh/topology.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/mesh_gauge_for.h"
#include "memshell/scene/normal_subspace.h"
#include "memshell/scene/validate_case_mesh.h"

namespace memshell::driver {

namespace {

// Passes of the previous-step stabilisation per step (the solve and its re-solves; scene.h):
// the shear energy is measured against the last converged state, so re-solving after
// re-referencing removes its bias; a pass that needs no Newton iteration means the
// unstabilised residual is within tolerance. Measured: ellipsoid -> sphere (level 2)
// E_bending 251.3849 after 8 passes, 251.3844 after 30 (4 pi kB = 251.3274);
// cases/demo.toml tip at 2 pN 9.56 / 9.93 / 10.13 nm after 1 / 8 / 30 passes: on open,
// tensed patches the passes keep letting the control net slide in-plane (a discretisation
// effect of the coarse mesh, h = 20 nm against lambda = 44.7 nm) and converge slowly; 8 is
// the compromise between bias and run time.
constexpr int kPassesClosed = 8, kPassesOpen = 1;
// Cap on the Uzawa updates of a multiplier field per step (local area, augmented rims); each
// update contracts max |J - 1| by a roughly constant factor (docs/solver.md "Local area
// incompressibility").
constexpr int kUzawaMax = 30;

solver::NewtonOptions newton_options(const model::Case& c, const scene::Scene& scene,
                                     const RunSettings& settings) {
  solver::NewtonOptions nopt;
  nopt.tolerance = c.solver.tolerance;
  nopt.max_iterations = c.solver.max_iterations;
  nopt.line_search = c.solver.line_search;
  nopt.trust_region = c.solver.trust_region;
  nopt.compute_inertia = c.solver.stability;
  nopt.stop = settings.stop;
  nopt.backend = settings.backend;
  nopt.linear.stop = settings.stop;
  nopt.linear.inertia_control = c.solver.inertia_control;
  // Load scale for the relative residual: the bending force of one element, kB / h (pN).
  // Without it a start in exact equilibrium with no forces at all (a flat, tensionless disk
  // at zero load) has only round-off as its reference and can never converge.
  nopt.residual_scale = std::abs(c.material.kB) / scene.edge_length();
  return nopt;
}

RelaxationLimits relaxation_limits(const model::Case& c, const scene::Scene& scene) {
  RelaxationLimits limits;
  const int asked = c.material.stabilisation ? c.material.stabilisation->passes : 0;
  limits.stabilisation_passes =
      (asked > 0 ? asked : (scene.loops().empty() ? kPassesClosed : kPassesOpen)) - 1;
  limits.multiplier_updates = kUzawaMax;
  limits.area_tolerance = c.constraints.area_tolerance;
  limits.settled_residual = std::sqrt(c.solver.tolerance);
  return limits;
}

}  // namespace

mesh::TriangleMesh prepare_mesh(const model::Case& c, const RunSettings& settings,
                                const Log& log, output::RunSummary& summary) {
  mesh::TriangleMesh m = scene::build_case_mesh(c, log, settings.max_memory_bytes);
  const mesh::Connectivity conn(m);
  const mesh::Topology topo = mesh::compute_topology(m, conn);
  for (const auto& w : scene::validate_case_mesh(c, m, conn.boundary_loops())) log.warning(w);
  // A membrane that passes through itself has no inside (its volume and pressure mean
  // nothing) and its contact is not modelled: such an input is refused unless asked for.
  const mesh::io::SelfIntersections crossings = mesh::io::find_self_intersections(m);
  if (crossings.count > 0) {
    const mesh::io::MeshProblem p = mesh::io::self_intersection_problems(
        crossings, settings.allow_self_intersections ? mesh::io::ProblemAction::reported
                                                     : mesh::io::ProblemAction::rejected)
                                        .front();
    if (!settings.allow_self_intersections) {
      const std::string key = c.mesh.file.empty() ? "mesh.generator" : "mesh.file";
      throw InputError("mesh " + m.source + " intersects itself: " + p.message +
                           " (--allow-self-intersections runs it anyway)",
                       c.file, key, c.line(key));
    }
    log.warning(m.source + ": the mesh intersects itself: " + p.message);
  }
  summary.mesh =
      output::MeshSummary{topo.vertices, topo.faces, topo.boundary_loops.size(), topo.genus};
  return m;
}

std::vector<model::Case> step_cases(const model::LoadedCase& loaded) {
  std::vector<model::Case> cases;
  for (std::size_t i = 0; i < loaded.model.continuation.values.size(); ++i)
    cases.push_back(model::case_at_step(loaded, i));
  return cases;
}

bool is_arc_length(const model::Case& c) {
  return c.continuation.method == model::Continuation::Method::arc_length;
}

Solvers make_solvers(const model::LoadedCase& loaded, const std::vector<model::Case>& cases,
                     const mesh::TriangleMesh& mesh, const RunSettings& settings,
                     const Log& log, output::RunSummary& summary) {
  const model::Case& c = loaded.model;
  Solvers s;
  s.scene = std::make_unique<scene::Scene>(cases.front(), mesh, cases, log);
  const scene::Scene& scene = *s.scene;
  summary.active_terms = scene.active_terms();
  switch (scene.update()) {
    case model::SolverSettings::Update::gauge: summary.in_plane = "gauge"; break;
    case model::SolverSettings::Update::normal: summary.in_plane = "normal"; break;
    default: summary.in_plane = "stabilisation";
  }
  summary.dofs = static_cast<std::size_t>(scene.assembler().free_dof_count());
  std::string terms;
  for (const auto& t : summary.active_terms) terms += " " + t;
  log.info("scene: " + std::to_string(scene.surface().control_count()) + " control points, " +
           std::to_string(summary.dofs) + " free dofs, " +
           std::to_string(scene.assembler().constraint_count()) + " constraints; terms:" + terms);
  // Newton's per-iteration lines go to the debug level: one progress line per step.
  s.newton_log = Log(
      [&log](LogLevel level, const std::string& msg) {
        if (level == LogLevel::warning)
          log.debug("newton: " + msg);
        else
          log.debug(msg);
      },
      LogLevel::debug);
  s.newton = std::make_unique<solver::NewtonSolver>(scene.assembler(),
                                                    newton_options(c, scene, settings), s.newton_log);
  if (scene.update() == model::SolverSettings::Update::normal)
    s.newton->set_subspace(scene::make_normal_update(
        *s.scene,
        c.solver.normals == model::SolverSettings::Normals::control ? scene::NormalSource::control
                                                                    : scene::NormalSource::limit,
        c.solver.normal_passes, c.file, c.line("solver.update"), s.newton_log));
  if (scene.update() == model::SolverSettings::Update::gauge) {
    // Where the gauge is not wired yet: refused, not solved with the rows half applied.
    if (scene.has_local_area())
      throw InputError("solver.update = \"gauge\" cannot hold local area incompressibility "
                       "(constraints.area = \"local\" fixes the parametrisation itself); use "
                       "\"full\"",
                       c.file, "solver.update", c.line("solver.update"));
    if (!scene.surface().closed())
      throw InputError("solver.update = \"gauge\" is for closed surfaces so far: on an open patch "
                       "its rows hold points that a prescribed rim or load would move, so reaction "
                       "forces and tube radii are wrong (docs/solver.md \"The mesh gauge\"); use "
                       "\"full\"",
                       c.file, "solver.update", c.line("solver.update"));
    if (c.continuation.method == model::Continuation::Method::arc_length)
      throw InputError("solver.update = \"gauge\" is not available with continuation.method = "
                       "\"arc_length\" yet; use \"full\"",
                       c.file, "solver.update", c.line("solver.update"));
    s.gauge = scene::make_mesh_gauge(scene);
    s.newton->set_gauge(s.gauge.get());
    if (c.material.stabilisation)
      log.warning(c.file + ": material.stabilisation is not used: the mesh gauge places the "
                  "control points (solver.update = \"full\" keeps the stabilisation)");
    log.info("mesh gauge: " + std::to_string(s.gauge->gauged_count()) +
             " control points held at their places among their neighbours");
  }
  if (scene.update() == model::SolverSettings::Update::normal && c.solver.stability)
    log.warning(c.file + ": solver.update = \"normal\" with solver.stability: "
                "negative_eigenvalues is the inertia of the normal (reduced) problem, but the "
                "smallest eigenvalues are the full Hessian's at a state balanced only in the "
                "normal directions (they may be negative); set solver.stability = false");
  s.relaxation = std::make_unique<Relaxation>(*s.scene, relaxation_limits(c, scene), log,
                                              settings.stop);
  return s;
}

std::unique_ptr<Path> make_path(const model::LoadedCase& loaded,
                                const std::vector<model::Case>& cases, Solvers& s,
                                const Log& log) {
  const PathContext context{loaded, cases, *s.scene, *s.newton, *s.relaxation, log, s.newton_log};
  if (is_arc_length(loaded.model)) return std::make_unique<ArcLengthPath>(context);
  return std::make_unique<LoadSteppingPath>(context);
}

}  // namespace memshell::driver
