// run_case: case -> Scene -> continuation of Newton solves -> outputs (run_case.h).
//
// The spine (deal.II style): build the scene once, then for every continuation step
//   ramp the scene parameters from the previous step's to this step's (ramp_parameter on a
//   load factor p in [0, 1]: the full step first, cut back on failure), relax the
//   previous-step stabilisation (re-solves against the new reference until the unstabilised
//   residual is within tolerance), record the step (StepRecord, vtp) and rewrite
//   summary.json + history.csv atomically.
// A failed step writes status "failed" with the reason and throws ConvergenceError (exit 3);
// the converged steps stay in history.csv and steps/. A stop (RunSettings::stop, set by the
// command line's signal handler) is read inside every Newton iteration, line search,
// corrector and Lanczos operation: the Interrupted it throws unwinds to here, where the
// outputs of the last converged step are already on disk; only the summary is rewritten,
// with status "interrupted".
// After every converged step out_dir/checkpoint.bin holds the state and the records
// (checkpoint.h); --resume DIR restores them and continues at the next step.
#include "memshell/scene/run_case.h"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <sstream>

#include "memshell/core/error.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/mesh/topology.h"
#include "memshell/output/vtk_writer.h"
#include "memshell/physics/quadrature_field.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/checkpoint.h"
#include "memshell/scene/measures.h"
#include "memshell/assembly/mesh_gauge.h"
#include "memshell/scene/normal_subspace.h"
#include "memshell/scene/scene.h"
#include "memshell/scene/step_stability.h"
#include "memshell/scene/validate_case_mesh.h"
#include "memshell/solver/arc_length.h"
#include "memshell/solver/load_stepping.h"
#include "memshell/solver/newton.h"
#include "memshell/model/overrides.h"

namespace memshell::scene {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool wants_field(const OutputSettings& o, const std::string& name) {
  if (o.fields.empty()) return true;
  for (const auto& f : o.fields)
    if (f == name) return true;
  return false;
}

// Relaxation passes of the previous-step stabilisation per step (scene.h): the shear
// energy is measured against the last converged state, so re-solving after re-referencing
// removes its bias; a pass that needs no Newton iteration means the unstabilised residual
// is within tolerance. Measured: ellipsoid -> sphere (level 2) E_bending 251.3849 after 8
// passes, 251.3844 after 30 (4 pi kB = 251.3274); cases/demo.toml tip at 2 pN 9.56 / 9.93 /
// 10.13 nm after 1 / 8 / 30 passes: on open, tensed patches the passes keep letting the
// control net slide in-plane (a discretisation effect of the coarse mesh, h = 20 nm against
// lambda = 44.7 nm) and converge slowly; 8 is the compromise between bias and run time.
constexpr int kPassesClosed = 8, kPassesOpen = 1;
// Cap on the Uzawa updates of the local area multiplier field per step (scene.h); each
// update contracts max |J - 1| by a roughly constant factor (docs/solver.md "Local area
// incompressibility").
constexpr int kUzawaMax = 30;

std::string table_text(const toml::table& t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

std::string node_text(const toml::node& n) {
  std::ostringstream os;
  os << toml::node_view<const toml::node>{&n};
  return os.str();
}

// First dotted key whose value differs between two case tables ("" if none found).
std::string first_difference(const toml::table& a, const toml::table& b, const std::string& at) {
  auto check = [&](const toml::table& x, const toml::table& y) -> std::string {
    for (const auto& [k, node] : x) {
      const std::string key = at.empty() ? std::string(k.str()) : at + "." + std::string(k.str());
      const toml::node* other = y.get(k.str());
      if (other == nullptr) return key;
      if (node.is_table() && other->is_table()) {
        const std::string d = first_difference(*node.as_table(), *other->as_table(), key);
        if (!d.empty()) return d;
      } else if (node_text(node) != node_text(*other)) {
        return key;
      }
    }
    return {};
  };
  std::string d = check(a, b);
  return d.empty() ? check(b, a) : d;
}

// Largest difference between two parameter sets of the same case structure, relative to the
// largest magnitude of each kind of number (the linearity check of arc-length continuation).
double parameter_mismatch(const SceneParameters& a, const SceneParameters& b) {
  double worst = 0.0;
  auto check = [&](const std::vector<double>& x, const std::vector<double>& y) {
    double size = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      size = std::max({size, std::abs(x[i]), std::abs(y[i])});
      diff = std::max(diff, std::abs(x[i] - y[i]));
    }
    if (x.size() != y.size()) diff = std::numeric_limits<double>::infinity();
    if (diff > 0.0) worst = std::max(worst, size > 0.0 ? diff / size : diff);
  };
  check({a.kB, a.tension, a.pressure, a.area_target, a.volume_target},
        {b.kB, b.tension, b.pressure, b.area_target, b.volume_target});
  check(a.H0, b.H0);
  check(a.load_values, b.load_values);
  check(a.slope_angles, b.slope_angles);
  check(a.rim_tensions, b.rim_tensions);
  return worst;
}

// The case with the continuation parameter set to p (loads with a `ramp` at t = (p - start) /
// (stop - start)), for method = arc_length where p is not one of the listed values.
Case case_at_parameter(const LoadedCase& loaded, double p) {
  const Continuation& k = loaded.model.continuation;
  toml::table table = loaded.table;
  set_key_path(table, k.parameter, toml::value<double>(p), loaded.file);
  Case c = parse_case(table, loaded.file);
  c.continuation = k;
  const double t = (p - k.values.front()) / (k.values.back() - k.values.front());
  for (auto& l : c.loads) l.value = load_magnitude(l, t);
  return c;
}

// A file of the resumed run directory into the new one (a resumed run writes a complete
// directory of its own): a hard link where the file system allows (no copy of large .vtp
// files), else a copy. A missing file is left missing (the .pvd lists what the run wrote).
void carry_over(const fs::path& from_dir, const fs::path& to_dir, const std::string& name) {
  const fs::path from = from_dir / name, to = to_dir / name;
  std::error_code ec;
  if (!fs::is_regular_file(from, ec) || fs::equivalent(from_dir, to_dir, ec)) return;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing, ec);
  if (ec) throw Error("cannot copy " + from.string() + " to " + to.string() + ": " + ec.message());
}

}  // namespace

output::RunSummary initial_summary(const LoadedCase& loaded) {
  output::RunSummary s;
  s.status = "failed";
  s.case_name = loaded.model.name;
  s.case_file = loaded.file;
  s.description = loaded.model.description;
  for (const auto& o : loaded.overrides) s.overrides.emplace_back(o.key, o.value);
  return s;
}

RunResult run_case(const LoadedCase& loaded, const RunSettings& settings, const Log& log) {
  const auto t0 = Clock::now();
  const Case& c = loaded.model;
  RunResult result;
  output::RunSummary& summary = result.summary;
  summary = initial_summary(loaded);

  // The checkpoint of a resumed run, refused before any work if it is from another case.
  const std::string case_text = table_text(loaded.table);
  std::optional<Checkpoint> resume;
  if (!settings.resume.empty()) {
    const fs::path file = settings.resume / kCheckpointFile;
    resume = read_checkpoint(file);
    if (resume->case_text != case_text) {
      std::string key;
      try {
        key = first_difference(loaded.table, toml::parse(resume->case_text), "");
      } catch (const std::exception&) {
      }
      throw InputError("case changed since the checkpoint was written" +
                           (key.empty() ? std::string() : " (" + key + " differs)") +
                           "; resume with the same case and --set arguments",
                       file.string(), key.empty() ? "--resume" : key);
    }
    if (resume->next_step > c.continuation.values.size())
      throw InputError("checkpoint has more steps than the case", file.string(), "--resume");
  }

  // Mesh and the checks that need it, before any work.
  const mesh::TriangleMesh m = build_case_mesh(c, log, settings.max_memory_bytes);
  std::vector<std::vector<mesh::VertexId>> loops;
  {
    const mesh::Connectivity conn(m);
    const mesh::Topology topo = mesh::compute_topology(m, conn);
    loops = conn.boundary_loops();
    for (const auto& w : validate_case_mesh(c, m, loops)) log.warning(w);
    summary.mesh =
        output::MeshSummary{topo.vertices, topo.faces, topo.boundary_loops.size(), topo.genus};
  }
  const std::size_t n_steps = c.continuation.values.size();
  std::vector<Case> step_cases;
  for (std::size_t i = 0; i < n_steps; ++i) step_cases.push_back(case_at_step(loaded, i));
  // Pseudo-arc-length continuation (solver/arc_length.h; docs/solver.md): one path from the
  // first to the last parameter value, each converged point a step of the outputs.
  const bool arc_length = c.continuation.method == Continuation::Method::arc_length;
  if (arc_length) {
    if (!settings.resume.empty())
      throw InputError("--resume is not supported with continuation.method = \"arc_length\" "
                       "(the checkpoint does not hold the path's tangent and step)",
                       c.file, "continuation.method", c.line("continuation.method"));
    // (constraints.area = "local": its Uzawa updates run inside each arc-length point, on
    // its hyperplane.) The rim multipliers' updates do not yet: their re-solves would be at
    // fixed parameter, singular at the limit points arc length is for.
    for (std::size_t bi = 0; bi < c.boundaries.size(); ++bi)
      if (c.boundaries[bi].augmented)
        throw InputError("boundary.enforcement = \"augmented\" (Uzawa updates between steps) "
                         "is not supported with continuation.method = \"arc_length\"",
                         c.file, "boundary[" + std::to_string(bi) + "].enforcement",
                         c.line("boundary[" + std::to_string(bi) + "].enforcement"));
  }
  const std::vector<Measure> measures = supported_measures(c, log);

  if (settings.threads > 0) omp_set_num_threads(settings.threads);

  auto write_outputs = [&]() {
    summary.wall_time_s = seconds_since(t0);
    output::write_summary(settings.out_dir / "summary.json", summary);
    output::write_history(settings.out_dir / "history.csv", summary.steps);
  };

  std::size_t solving = 0;  // the step being solved (for the interrupted summary)
  try {
    Scene scene(step_cases.front(), m, step_cases, log);
    summary.active_terms = scene.active_terms();
    summary.dofs = static_cast<std::size_t>(scene.assembler().free_dof_count());
    log.info("scene: " + std::to_string(scene.surface().control_count()) + " control points, " +
             std::to_string(summary.dofs) + " free dofs, " +
             std::to_string(scene.assembler().constraint_count()) + " constraints; terms:" + [&] {
               std::string s;
               for (const auto& t : summary.active_terms) s += " " + t;
               return s;
             }());

    solver::NewtonOptions nopt;
    nopt.tolerance = c.solver.tolerance;
    nopt.max_iterations = c.solver.max_iterations;
    nopt.line_search = c.solver.line_search;
    nopt.trust_region = c.solver.trust_region;
    nopt.compute_inertia = c.solver.stability;
    nopt.stop = settings.stop;
    nopt.linear.stop = settings.stop;
    nopt.linear.inertia_control = c.solver.inertia_control;
    // Load scale for the relative residual: the bending force of one element, kB / h (pN).
    // Without it a start in exact equilibrium with no forces at all (a flat, tensionless
    // disk at zero load) has only round-off as its reference and can never converge.
    nopt.residual_scale = std::abs(c.material.kB) / scene.edge_length();
    // Newton's per-iteration lines go to the debug level: one progress line per step.
    const Log newton_log(
        [&log](LogLevel level, const std::string& msg) {
          if (level == LogLevel::warning)
            log.debug("newton: " + msg);
          else
            log.debug(msg);
        },
        LogLevel::debug);
    solver::NewtonSolver newton(scene.assembler(), nopt, newton_log);
    // Arc length: the scene's numbers at parameter p. Interpolated between the start and stop
    // cases where they depend linearly on the parameter (loads, tension, kB, pressure, H0
    // values, constraint targets; checked at the midpoint), else rebuilt from the case at p
    // (a coat radius, the coat size: H0 at a point is a tanh of it). Rebuilding parses
    // the case and evaluates the fields, ~ms, three times per corrector iteration (p, p +- h
    // for dF/dp), so it is kept for the parameters that need it.
    const SceneParameters arc_from = scene.parameters(step_cases.front());
    const SceneParameters arc_to = scene.parameters(step_cases.back());
    const double arc_p0 = c.continuation.values.front(), arc_p1 = c.continuation.values.back();
    bool arc_linear = true;
    if (arc_length) {
      const double mid = 0.5 * (arc_p0 + arc_p1);
      const double mismatch =
          parameter_mismatch(scene.parameters(case_at_parameter(loaded, mid)),
                             interpolate(arc_from, arc_to, (mid - arc_p0) / (arc_p1 - arc_p0)));
      arc_linear = !(mismatch > 1e-9);
      if (!arc_linear)
        log.info("arc length: '" + c.continuation.parameter +
                 fmt("' enters the problem nonlinearly (the midpoint case differs from the "
                     "interpolation by %.3g relative): the scene's numbers are rebuilt from "
                     "the case at each parameter value",
                     mismatch));
    }
    const auto arc_parameters = [&](double p) {
      return arc_linear ? interpolate(arc_from, arc_to, (p - arc_p0) / (arc_p1 - arc_p0))
                        : scene.parameters(case_at_parameter(loaded, p));
    };
    if (c.solver.update == SolverSettings::Update::normal)
      newton.set_subspace(make_normal_update(
          scene,
          c.solver.normals == SolverSettings::Normals::control ? NormalSource::control
                                                               : NormalSource::limit,
          c.solver.normal_passes, c.file, c.line("solver.update"), newton_log));
    std::unique_ptr<assembly::MeshGauge> gauge;
    if (c.solver.update == SolverSettings::Update::gauge) {
      gauge = std::make_unique<assembly::MeshGauge>(scene.surface().control_mesh(),
                                                    scene.assembler());
      newton.set_gauge(gauge.get());
      log.info("mesh gauge: " + std::to_string(gauge->gauged_count()) +
               " control points held at the tangential centroids of their neighbours");
      if (c.solver.stability && c.solver.eigenvalues > 0)
        log.info("mesh gauge: the smallest eigenpairs are not computed (negative_eigenvalues is "
                 "the constrained inertia of Newton's last factorisation)");
    }
    if (c.solver.update == SolverSettings::Update::normal && c.solver.stability)
      log.warning(c.file + ": solver.update = \"normal\" with solver.stability: "
                  "negative_eigenvalues is the inertia of the normal (reduced) problem, but the "
                  "smallest eigenvalues are the full Hessian's at a state balanced only in the "
                  "normal directions (they may be negative); set solver.stability = false");
    assembly::State state = scene.initial_state();
    std::size_t first_step = 0;
    if (resume) {
      const auto controls = static_cast<Eigen::Index>(scene.surface().control_count());
      const std::size_t local_area_points = scene.local_multiplier_values().size();
      if (resume->state.x.rows() != controls ||
          resume->state.multipliers.size() != scene.assembler().constraint_count() ||
          resume->local_area_multipliers.size() != local_area_points ||
          resume->rim_multipliers.size() != scene.rim_multiplier_values().size())
        throw InputError("checkpoint state does not fit the scene of this case",
                         (settings.resume / kCheckpointFile).string(), "--resume");
      // Local area and augmented rims: continue with the converged multiplier fields.
      if (local_area_points > 0) scene.set_local_multiplier_values(resume->local_area_multipliers);
      if (scene.has_rim_multipliers()) scene.set_rim_multiplier_values(resume->rim_multipliers);
      first_step = resume->next_step;
      summary.steps = resume->records;
      summary.critical_points = resume->critical_points;
      log.info("resuming at step " + std::to_string(first_step) + " of " +
               std::to_string(n_steps) + " from " + settings.resume.string());
    }

    // Output geometry of the reference (displacement = current - reference display points).
    const int splits = std::max(1, c.output.refine);
    const Eigen::MatrixX3d X0 = state.x;  // the start, also when resuming
    const discretisation::LimitMesh ref_mesh = scene.surface_at(X0).limit_mesh(splits);
    const std::size_t n_display = ref_mesh.mesh.vertex_count();
    // H0 over the reference display points for the step being written (the field may be
    // ramped: coat radius, H0 inside), so evaluated per written step, not once.
    const auto H0_display = [&] { return scene.H0_at(ref_mesh.mesh.positions.raw()); };
    fs::create_directories(settings.out_dir / "steps");
    std::vector<std::pair<double, std::string>> pvd;

    // Load factor 0 (the unloaded start) for load stepping without a ramped parameter.
    Case c_start = loaded.model;
    for (auto& l : c_start.loads) l.value = load_magnitude(l, 0.0);
    SceneParameters previous = c.continuation.parameter.empty()
                                   ? scene.parameters(c_start)
                                   : scene.parameters(step_cases.front());
    // The start satisfies the constraints at its own area and volume: ramp the targets from
    // there, so that a cut-back of the first step moves gradually (e.g. a reduced volume
    // 0.99 imposed on an ellipsoid of v = 0.9986).
    previous.area_target = scene.initial_area();
    previous.volume_target = scene.initial_volume();

    solver::LoadSteppingOptions lso;
    lso.start = 0.0;
    lso.end = 1.0;
    lso.initial_step = 1.0;  // the whole step first; cut back only on failure
    lso.max_step = 1.0;
    lso.cutback = 0.5;
    lso.min_step = std::pow(0.5, c.continuation.max_cutbacks) * (1.0 - 1e-12);
    lso.growth = c.continuation.adaptive ? 1.5 : 2.0;
    lso.solve_at_start = false;
    lso.extrapolate = true;

    // Steps of the run: the case's values, or at most max_steps + 1 points of the arc.
    const std::size_t total_steps =
        arc_length ? static_cast<std::size_t>(c.continuation.arc_length.max_steps) + 1 : n_steps;
    const auto writes_vtp = [&](std::size_t i, bool last) {
      return last || i % static_cast<std::size_t>(std::max(1, c.output.every)) == 0;
    };
    if (resume) {
      // Continue exactly where the uninterrupted run would be after step first_step - 1:
      // its state, ramp origin and stabilisation reference (the converged x).
      state = resume->state;
      for (std::size_t k = 0; k < first_step; ++k)
        if (writes_vtp(k, k + 1 == n_steps)) {
          char name[64];
          std::snprintf(name, sizeof name, "steps/step_%04d.vtp", static_cast<int>(k));
          pvd.emplace_back(c.continuation.values[k], name);
          carry_over(settings.resume, settings.out_dir, name);
        }
      // The new directory is complete from the start: the earlier steps' series and the
      // checkpoint to resume from again, whatever happens to the next step.
      output::write_pvd(settings.out_dir / "result.pvd", pvd);
      write_checkpoint(settings.out_dir / kCheckpointFile, *resume);
      if (first_step > 0) {
        previous = scene.parameters(step_cases[first_step - 1]);
        scene.apply_case(step_cases[first_step - 1]);
        scene.set_reference_configuration(state.x);
      }
      if (first_step == n_steps) {
        for (const auto& format : c.output.formats)
          carry_over(settings.resume, settings.out_dir, "final." + format);
        summary.status = "converged";
        summary.reason = "";
        write_outputs();
      }
    }

    // Progress (RunSettings::progress): the ETA extrapolates the mean time of the steps
    // solved so far in this run.
    const auto t_run = Clock::now();
    RunProgress progress;
    progress.steps = total_steps;
    auto report = [&](bool step_done) {
      if (!settings.progress) return;
      progress.step_done = step_done;
      progress.elapsed_s = seconds_since(t_run);
      const std::size_t done = progress.step - first_step - (step_done ? 0 : 1);
      progress.eta_s = done > 0 ? progress.elapsed_s / static_cast<double>(done) *
                                      static_cast<double>(total_steps - progress.step + (step_done ? 0 : 1))
                                : -1.0;
      settings.progress(progress);
    };
    newton.set_observer([&](const solver::NewtonIteration& row) {
      progress.newton_iteration = row.iteration;
      progress.relative_residual = row.relative_residual;
      report(false);
    });

    // Stability of the previous converged step (critical points between steps).
    std::optional<StateStability> previous_stability;
    std::vector<std::string> unrelaxed;  // steps whose stabilisation passes did not finish
    // A step whose Uzawa updates ended above constraints.area_tolerance (a note, not a failure).
    const auto area_not_met = [&](std::size_t i, int updates, double error) {
      const std::string note =
          "step " + std::to_string(i) + ": local area J = 1 not reached after " +
          std::to_string(updates) + fmt(" Uzawa updates (max |J - 1| = %.3e > ", error) +
          fmt("%.1e; raise constraints.area_modulus)", c.constraints.area_tolerance);
      log.warning(note);
      unrelaxed.push_back(note);
    };
    double eigen_seconds = 0.0;
    bool warned_inactive = false;
    // Arc length: the path object (one point per step) and, for the limit-point estimate, the
    // (arc length, parameter) of the last points. The relaxation after a point runs inside
    // the arc-length step, on its hyperplane (arc_length.h: well posed at a limit point, where
    // a re-solve at fixed parameter is singular): the previous-step stabilisation's passes
    // (relax_passes as for load steps) and, with area = "local", the Uzawa updates of the
    // multiplier field, both in the same passes as in the load-stepping loop below.
    std::optional<solver::ArcLengthContinuation> arc;
    std::vector<std::pair<double, double>> arc_history;
    double arc_previous_tangent = 0.0;
    // Per arc-length point (reset at its pass 0): passes of each kind that the point is in
    // equilibrium with, and what the pass being run changed (for undo).
    struct ArcRelaxCount {
      int stabilisation = 0, uzawa = 0;
      bool stab_now = false, area_now = false;
      bool stab_capped = false;  // the stabilisation ran out of passes still moving
      // After a failed pass (undo): no more re-referencing at this point, and the Uzawa step
      // lambda <- lambda + damping K_a (J - 1) halved (doubled again after a converged pass).
      bool stab_blocked = false, just_failed = false;
      double damping = 1.0;
      std::optional<Eigen::MatrixX3d> reference, previous_reference;  // unset: state.X at start
      std::vector<double> lambda_before;
    } arc_relax;
    if (arc_length) {
      const auto& k = c.continuation.arc_length;
      solver::ArcLengthOptions ao;
      ao.start = arc_p0;
      ao.end = arc_p1;
      ao.initial_step = k.initial_step;
      ao.min_step = k.min_step;
      ao.max_step = k.max_step;
      ao.max_steps = k.max_steps;
      ao.scale = k.scale;
      const bool relax = scene.stabilisation_follows_steps() && scene.stabilisation_modulus() > 0.0;
      const int asked = c.material.stabilisation ? c.material.stabilisation->passes : 0;
      const int stab_max =
          relax ? (asked > 0 ? asked : (scene.loops().empty() ? kPassesClosed : kPassesOpen)) - 1 : 0;
      const bool local = scene.has_local_area();
      ao.relax_passes = local ? std::max(stab_max, kUzawaMax) : stab_max;
      const auto rereference = [&](assembly::State& s) {
        scene.set_reference_configuration(s.x);
        if (scene.rereferences_state()) assembly::Assembler::rereference(s);
      };
      solver::ArcRelaxation relaxation;
      if (local) {
        const double tol = c.constraints.area_tolerance;
        relaxation.pending = [&, stab_max, tol](const assembly::State& s, int pass, bool settled) {
          if (pass == 0) {
            arc_relax.stabilisation = arc_relax.uzawa = 0;
            arc_relax.stab_blocked = arc_relax.just_failed = false;
            arc_relax.damping = 1.0;
          }
          arc_relax.stab_now =
              !arc_relax.stab_blocked && arc_relax.stabilisation < stab_max && !settled;
          arc_relax.stab_capped = stab_max > 0 && arc_relax.stabilisation == stab_max && !settled;
          // (the weak form takes at least one update per point, as per load step below)
          arc_relax.area_now = arc_relax.uzawa < kUzawaMax &&
                               (scene.local_area_error(s) > tol ||
                                (pass == 0 && scene.has_weak_local_area()));
          return arc_relax.stab_now || arc_relax.area_now;
        };
        relaxation.apply = [&, rereference](assembly::State& s) {
          if (arc_relax.stab_now) {
            arc_relax.previous_reference = arc_relax.reference ? *arc_relax.reference : s.X;
            arc_relax.reference = s.x;
            rereference(s);
            ++arc_relax.stabilisation;
          }
          if (arc_relax.area_now) {
            if (!arc_relax.just_failed) arc_relax.damping = std::min(1.0, 2.0 * arc_relax.damping);
            arc_relax.lambda_before = scene.local_multiplier_values();
            scene.update_local_area(s);
            if (arc_relax.damping < 1.0) {
              std::vector<double> lambda = scene.local_multiplier_values();
              for (std::size_t q = 0; q < lambda.size(); ++q)
                lambda[q] = arc_relax.lambda_before[q] +
                            arc_relax.damping * (lambda[q] - arc_relax.lambda_before[q]);
              scene.set_local_multiplier_values(lambda);
            }
            ++arc_relax.uzawa;
          }
          arc_relax.just_failed = false;
        };
        relaxation.undo = [&, rereference](assembly::State& s) {
          if (arc_relax.stab_now) {
            assembly::State back = s;
            back.x = *arc_relax.previous_reference;
            rereference(back);
            s.X = back.X;
            arc_relax.reference = arc_relax.previous_reference;
            --arc_relax.stabilisation;
          }
          if (arc_relax.area_now) {
            scene.set_local_multiplier_values(arc_relax.lambda_before);
            --arc_relax.uzawa;
          }
          // Try again with less: without the re-reference, with half the Uzawa step (measured
          // on cases/budding_snap_arc.toml where the neck closes: max |J - 1| jumps to 1e-4 in
          // one corrector, and the full update lambda += K_a (J - 1) leaves a residual the
          // corrector cannot reduce at any step length down to 1/64).
          arc_relax.stab_blocked = arc_relax.stab_blocked || arc_relax.stab_now;
          if (arc_relax.area_now) arc_relax.damping *= 0.5;
          arc_relax.just_failed = true;
          return arc_relax.damping >= 1.0 / 64.0;
        };
        relaxation.secant_before_passes = true;
      } else if (stab_max > 0) {
        relaxation = solver::ArcRelaxation(solver::ArcRelax(rereference));
      }
      arc.emplace(
          newton, ao, [&](double p, assembly::State&) { scene.apply(arc_parameters(p)); },
          std::move(relaxation), newton_log);
    }
    // Arc length with continuation.branch_switch: a bifurcation found at step i is left at
    // the next step, from the re-solve nearest the critical point along its mode
    // (ArcLengthContinuation::switch_branch). arc_branch_start: the first point of the
    // branch being followed (limit points and crossings are looked for along one branch).
    struct ArcSwitch {
      assembly::State state;
      double parameter;
      Eigen::VectorXd mode, mode_multipliers;
    };
    std::optional<ArcSwitch> arc_switch;
    std::size_t arc_branch_start = 0;
    int arc_switches = 0;
    double arc_step_start_parameter = arc_p0;  // the parameter of step_start below
    for (std::size_t i = first_step; arc_length || i < n_steps; ++i) {
      const auto ts = Clock::now();
      solving = i;
      settings.stop.throw_if_stopped();
      if (arc_switch) {
        // Keller's branch switching (arc_length.h): the first predictor moves along the mode
        // by `branch_amplitude` mean edge lengths (largest control-point component).
        const double umax =
            solver::mode_displacement(scene.assembler(), arc_switch->mode).cwiseAbs().maxCoeff();
        const double step = c.continuation.branch_amplitude * scene.edge_length() *
                            arc_switch->mode.norm() / (arc->scale() * umax);
        state = arc_switch->state;
        scene.apply(arc_parameters(arc_switch->parameter));
        arc->switch_branch(state, arc_switch->parameter, arc_switch->mode,
                           arc_switch->mode_multipliers, step);
        arc_step_start_parameter = arc_switch->parameter;
        arc_branch_start = i;
        ++arc_switches;
        arc_switch.reset();
      }
      const assembly::State step_start = state;  // re-solves inside the step start here
      progress.step = i + 1;
      progress.parameter = arc_length ? arc->parameter() : c.continuation.values[i];
      SceneParameters target = arc_length ? SceneParameters{} : scene.parameters(step_cases[i]);
      int iterations = 0;
      solver::NewtonResult last;
      double step_parameter = arc_length ? 0.0 : c.continuation.values[i];
      solver::ArcLengthPoint arc_point;
      if (arc_length) {
        if (!(i == 0 ? arc->start(state, arc_point) : arc->next(state, arc_point))) {
          summary.status = "failed";
          summary.reason = "arc-length continuation stopped after " + std::to_string(i) +
                           " points: " + arc->message();
          write_outputs();
          log.warning(summary.reason);
          throw ConvergenceError(summary.reason + " (" + std::to_string(summary.steps.size()) +
                                     " converged steps kept in " + settings.out_dir.string() + ")",
                                 static_cast<int>(i), last.relative_residual);
        }
        step_parameter = arc_point.parameter;
        target = arc_parameters(step_parameter);
        last = arc_point.newton;
        iterations = arc_point.newton.iterations;
        arc_history.emplace_back(arc_point.arc_length, step_parameter);
        if (!arc_point.relaxed)
          unrelaxed.push_back("step " + std::to_string(i) + ": " +
                              (scene.has_local_area() ? "the relaxation passes (stabilisation, "
                                                        "local area): "
                                                      : "the in-plane stabilisation: ") +
                              arc_point.relax_note);
      } else {
        const solver::LoadSteppingResult lr = solver::ramp_parameter(
            newton, state, lso,
            [&](double p, assembly::State&) { scene.apply(interpolate(previous, target, p)); },
            [&](const solver::LoadStep& st, assembly::State& s) {
              iterations += st.newton.iterations;
              last = st.newton;
              scene.set_reference_configuration(s.x);
              if (scene.rereferences_state()) assembly::Assembler::rereference(s);
            },
            newton_log);
        if (!lr.completed) {
          summary.status = "failed";
          summary.reason = "step " + std::to_string(i) + " (parameter " +
                           fmt("%g", c.continuation.values[i]) + ") did not converge: " + lr.message;
          write_outputs();
          log.warning(summary.reason);
          throw ConvergenceError(summary.reason + " (" + std::to_string(summary.steps.size()) +
                                     " converged steps kept in " + settings.out_dir.string() + ")",
                                 static_cast<int>(i), last.relative_residual);
        }
        scene.apply_case(step_cases[i]);
      }
      // Relaxation after the step: passes of the previous-step stabilisation (re-solve
      // against the re-referenced shear metric) and, with area = "local", Uzawa updates
      // lambda <- lambda + K_a (J - 1) of the multiplier field, each followed by one Newton
      // re-solve, until both are done (scene.h; docs/solver.md "Local area
      // incompressibility").
      // (arc length: both ran inside the arc-length point, its counts are arc_relax's)
      int passes = arc_length ? arc_point.passes : 0;
      int uzawa = arc_length && scene.has_local_area() ? arc_relax.uzawa : 0;
      const int asked = c.material.stabilisation ? c.material.stabilisation->passes : 0;
      const int max_passes =
          (asked > 0 ? asked : (scene.loops().empty() ? kPassesClosed : kPassesOpen)) - 1;
      const bool relax_stabilisation =
          scene.stabilisation_follows_steps() && scene.stabilisation_modulus() > 0.0;
      // (arc length: the passes ran inside the arc-length step)
      bool stab_pending = relax_stabilisation && max_passes > 0 && !arc_length;
      double area_error = scene.local_area_error(state);
      // The weak form takes at least one update per step: its penalty alone can meet the
      // tolerance (K_a g_a / m_a carries the tension, lambda_a may still be 0), and lambda_a
      // is what the step reports as the local tension.
      bool area_pending =
          scene.has_local_area() && !arc_length &&
          (area_error > c.constraints.area_tolerance || scene.has_weak_local_area());
      if (arc_length && scene.has_local_area()) {
        passes = arc_relax.stabilisation;
        if (arc_relax.stab_blocked)
          unrelaxed.push_back("step " + std::to_string(i) + ": a stabilisation pass did not "
                              "converge; the point keeps the reference before it");
        if (arc_relax.stab_capped)
          unrelaxed.push_back("step " + std::to_string(i) + ": the in-plane stabilisation was "
                              "still moving after the last of " + std::to_string(passes + 1) +
                              " passes (raise material.stabilisation.passes)");
        if (area_error > c.constraints.area_tolerance) area_not_met(i, uzawa, area_error);
      }
      // Augmented-Lagrangian rims (boundary.N.enforcement = "augmented"): the same loop
      // updates their multipliers l <- l + k mismatch (Scene::update_rim_multipliers).
      Scene::RimConditionError rim_error = scene.rim_condition_error(state);
      bool rim_pending = scene.has_rim_multipliers() && !rim_error.met;
      int rim_updates = 0;
      while (stab_pending || area_pending || rim_pending) {
        settings.stop.throw_if_stopped();
        if (stab_pending) {
          scene.set_reference_configuration(state.x);
          if (scene.rereferences_state()) assembly::Assembler::rereference(state);
        }
        std::optional<std::vector<double>> lambda_before;
        if (area_pending) {
          lambda_before = scene.local_multiplier_values();
          scene.update_local_area(state);
          ++uzawa;
        }
        std::optional<std::vector<physics::QuadratureField>> rim_before;
        if (rim_pending) {
          rim_before = scene.rim_multipliers();
          scene.update_rim_multipliers(state);
          ++rim_updates;
        }
        assembly::State trial = state;
        solver::NewtonResult nr = newton.solve(trial);
        if (!nr.converged()) {
          const std::string what =
              stab_pending ? "stabilisation pass " + std::to_string(passes + 2)
              : area_pending ? "local area Uzawa update " + std::to_string(uzawa)
                             : "rim multiplier update " + std::to_string(rim_updates);
          const std::string note = what + " of step " + std::to_string(i) +
                                   " did not converge (" + nr.message +
                                   "); the step keeps the state of the pass before";
          if (lambda_before) scene.set_local_multiplier_values(*lambda_before);
          if (rim_before) scene.set_rim_multipliers(*rim_before);
          log.warning(note);
          unrelaxed.push_back(note);
          break;
        }
        iterations += nr.iterations;
        // Stabilisation done when the pass starts in equilibrium of the unstabilised problem
        // to sqrt(tolerance) (the stabilisation gradient vanishes at its reference; energies
        // are stationary, so their error is second order in that residual).
        const double start_residual =
            nr.history.empty() ? 0.0 : nr.history.front().relative_residual;
        const bool stab_done =
            nr.iterations == 0 || start_residual <= std::sqrt(c.solver.tolerance);
        state = trial;
        last = std::move(nr);
        if (stab_pending) {
          if (stab_done) {
            stab_pending = false;
          } else if (++passes == max_passes) {
            stab_pending = false;
            unrelaxed.push_back("step " + std::to_string(i) + ": the in-plane stabilisation was "
                                "still moving after the last of " + std::to_string(max_passes + 1) +
                                " passes (raise material.stabilisation.passes)");
          }
        }
        if (scene.has_local_area()) {
          area_error = scene.local_area_error(state);
          log.debug(fmt("step %.0f: Uzawa update %.0f, max |J - 1| = %.3e, mean multiplier "
                        "%.6g pN/nm",
                        double(i), double(uzawa), area_error, scene.mean_local_multiplier()));
          area_pending = area_error > c.constraints.area_tolerance;
          if (area_pending && uzawa == kUzawaMax) {
            area_pending = false;
            area_not_met(i, kUzawaMax, area_error);
          }
        }
        if (scene.has_rim_multipliers()) {
          rim_error = scene.rim_condition_error(state);
          log.debug(fmt("step %.0f: rim multiplier update %.0f, max |<s>| = %.3e, ",
                        double(i), double(rim_updates), rim_error.slope) +
                    fmt("max |<x - x*>| = %.3e nm, max |l_slope| = %.4g pN", rim_error.position,
                        scene.max_slope_multiplier()));
          rim_pending = !rim_error.met;
          if (rim_pending && rim_updates == kUzawaMax) {
            rim_pending = false;
            const std::string note =
                "step " + std::to_string(i) + ": rim conditions not met after " +
                std::to_string(kUzawaMax) +
                fmt(" multiplier updates (max |<s>| = %.3e, max |<x - x*>| = %.3e nm; "
                    "raise boundary.N.position_penalty, boundary.N.penalty or boundary.N.tolerance)",
                    rim_error.slope, rim_error.position);
            log.warning(note);
            unrelaxed.push_back(note);
          }
        }
      }
      // (arc length: not here. The path object re-references inside its passes and hands
      // back a point in equilibrium with the reference it leaves; re-referencing it here
      // moved the start point off the path, and no corrector from it converged: arc_length.h.)
      if (relax_stabilisation && !arc_length) {
        scene.set_reference_configuration(state.x);
        if (scene.rereferences_state()) assembly::Assembler::rereference(state);
      }

      // --- Stability: smallest eigenpairs, critical points (docs/stability.md) ---
      std::optional<StateStability> stability;
      std::optional<output::CriticalPointRecord> critical;
      if (c.solver.stability) {
        const auto te = Clock::now();
        // With the mesh gauge the eigenpairs of the full Hessian are not those of the
        // constrained problem: only Newton's exact constrained inertia is reported.
        stability = analyse_state(scene.assembler(), state, step_parameter,
                                  last.inertia.known() ? last.inertia.negative : -1,
                                  gauge ? 0 : c.solver.eigenvalues, settings.stop);
        eigen_seconds = seconds_since(te);
        if (stability->pairs.inactive_dofs > 0 && !warned_inactive) {
          warned_inactive = true;
          log.warning(std::to_string(stability->pairs.inactive_dofs) +
                      " free dofs carry no stiffness (no term touches them: exact zero "
                      "eigenvalues, so negative_eigenvalues is unknown); left out of the eigen "
                      "analysis");
        }
        if (c.solver.eigenvalues > 0 && !stability->pairs.ok)
          log.warning("step " + std::to_string(i) +
                      ": smallest eigenpairs not computed: " + stability->pairs.failure);
        // The count of the eigenpairs' Hessian against Newton's (step_stability.h): a
        // difference means a mode within the stabilisation's prestress of zero, so the
        // verdict "stable" or "unstable" of that mode is not the membrane's but the
        // stabilisation's (docs/stability.md §7).
        // (Not with normal-only updates: Newton's count is then that of the reduced, normal
        // problem, the eigenpairs' that of the full one.)
        const bool comparable_counts = c.solver.update == SolverSettings::Update::full;
        if (comparable_counts && c.solver.eigenvalues > 0 && stability->negative_here >= 0 &&
            stability->sample.negative >= 0 && stability->negative_here != stability->sample.negative)
          log.warning("step " + std::to_string(i) + ": " +
                      std::to_string(stability->sample.negative) +
                      " negative eigenvalues at convergence, " +
                      std::to_string(stability->negative_here) +
                      " after the stabilisation's re-reference (the smallest eigenvalues are "
                      "those of the latter; history column negative_rereferenced): a mode lies "
                      "within the in-plane stabilisation's prestress of zero, so its sign is the "
                      "stabilisation's, not the membrane's (docs/stability.md §7)");
        // Critical points between steps: the count changed. Load stepping locates them by
        // re-solves at fixed parameter inside the step. Arc length: where the path turns,
        // the limit point below (re-solves at fixed p are singular there); a change of the
        // count without a turn is a crossing of the branch (a bifurcation), located by the
        // same re-solves between the two points, which are regular there, with the path's
        // reference kept (arc_length.h). Not across a branch switch: the previous step is on
        // the other branch.
        const bool arc_turned = arc_length && i >= 2 &&
                                arc_point.tangent_parameter * arc_previous_tangent < 0.0;
        if (previous_stability && i > 0 && !(arc_length && (arc_turned || i <= arc_branch_start)) &&
            solver::crosses_critical(previous_stability->sample, stability->sample)) {
          const int j = std::max(0, std::min(previous_stability->sample.negative,
                                             stability->sample.negative));
          const double p0 = arc_length ? arc_step_start_parameter : c.continuation.values[i - 1];
          const double p1 = arc_length ? step_parameter : c.continuation.values[i];
          const StepCritical cr = analyse_crossing(
              scene, newton, arc_length ? arc_parameters(p0) : previous, target, step_start,
              *previous_stability, state, *stability, std::max(c.solver.eigenvalues, j + 1),
              c.solver.locate_critical,
              arc_length ? CrossingReference::keep : CrossingReference::step_start);
          critical = output::CriticalPointRecord{static_cast<int>(summary.steps.size()),
                                                 p0 + cr.t * (p1 - p0),
                                                 solver::to_string(cr.classification.type),
                                                 cr.eigenvalue,
                                                 cr.index,
                                                 cr.classification.cosine,
                                                 cr.located};
          log.info(std::string("critical point between steps ") + std::to_string(i - 1) +
                   " and " + std::to_string(i) + ": parameter " + fmt("%.8g", critical->parameter) +
                   ", negative eigenvalues " + std::to_string(previous_stability->sample.negative) +
                   " -> " + std::to_string(stability->sample.negative) + ", " + critical->type +
                   fmt(" (cosine %.2e, %.0f re-solves)", critical->cosine, cr.samples));
          // Arc length: a crossing classified as a fold is the path's own turn one point
          // before or after this one (the count and dp/ds change a step apart near a
          // fold); it is recorded where the path turns (below), not twice.
          if (arc_length && cr.classification.type == solver::CriticalType::limit_point) {
            log.info("  (a fold: recorded where the path turns)");
            critical.reset();
          }
          // Branch switching. Arc length: at the next step, along the crossing mode of the
          // re-solve nearest the critical point. Load stepping: perturb along the most
          // unstable mode of the step's end state and minimise.
          const auto& pairs = stability->pairs;
          const bool bifurcation = cr.classification.type == solver::CriticalType::bifurcation;
          // One switch per run (the branch the path leaves is the one it started on; later
          // bifurcations on the new branch are reported, not followed: a second switch at
          // the pear branch's own bifurcation sent the path round a loop of other branches).
          if (arc_length && c.continuation.branch_switch && arc_switches == 0 && bifurcation &&
              cr.mode.size() > 0) {
            arc_switch = ArcSwitch{cr.state, p0 + cr.state_t * (p1 - p0), cr.mode,
                                   cr.mode_multipliers};
            log.info("branch switch requested: the next point leaves the branch at parameter " +
                     fmt("%.8g along the crossing mode", arc_switch->parameter));
          } else if (!arc_length && c.continuation.branch_switch && bifurcation && pairs.ok &&
                     pairs.values.size() > 0 && pairs.values[0] < 0.0) {
            const BranchSwitch bs =
                switch_branch(newton, state, pairs.vectors.col(0),
                              c.continuation.branch_amplitude * scene.edge_length());
            iterations += bs.iterations;
            if (bs.converged) {
              state = bs.state;
              last = bs.newton;
              scene.set_reference_configuration(state.x);
              if (scene.rereferences_state()) assembly::Assembler::rereference(state);
              stability = analyse_state(scene.assembler(), state, step_parameter,
                                        last.inertia.known() ? last.inertia.negative : -1,
                                        c.solver.eigenvalues, settings.stop);
              log.info("branch switch at step " + std::to_string(i) + fmt(": along %+.0f x mode 0", bs.sign) +
                       ", negative eigenvalues now " + std::to_string(stability->sample.negative) +
                       fmt(", energy %.8g pN nm", last.energy.total));
            } else {
              log.warning("branch switch at step " + std::to_string(i) + " failed (" +
                          bs.newton.message + "); staying on the unstable branch");
            }
          }
        }
      }

      // Arc length: a limit point where dp/ds changes sign between the secants arriving at
      // the last two points. Parameter: the vertex of the parabola p(s) through the last
      // three points; cosine |q^T F_p| / (|q| |F_p|) with q the smallest eigenmode here and F_p
      // = dF/dp (central difference of the residual): far from 0 at a limit point
      // (docs/stability.md). The negative eigenvalue count changes there too (step records).
      // After a branch switch: the tangents from the second point of the new branch on, the
      // parabola once three points lie on it.
      if (arc_length && i >= 2 && i > arc_branch_start &&
          arc_point.tangent_parameter * arc_previous_tangent < 0.0) {
        const auto [s0, p0] = arc_history[i - 2];
        const auto [s1, p1] = arc_history[i - 1];
        const auto [s2, p2] = arc_history[i];
        double p_turn = p1;
        const double d1 = (p1 - p0) / (s1 - s0), a2 = ((p2 - p1) / (s2 - s1) - d1) / (s2 - s0);
        if (i - 2 >= arc_branch_start && a2 != 0.0 && std::isfinite(a2)) {
          const double sv = 0.5 * (s0 + s1) - d1 / (2.0 * a2);
          if (sv >= s0 && sv <= s2) p_turn = p0 + d1 * (sv - s0) + a2 * (sv - s0) * (sv - s1);
        }
        output::CriticalPointRecord cr;
        cr.step = static_cast<int>(summary.steps.size());
        cr.parameter = p_turn;
        cr.type = "limit_point";
        cr.located = false;
        if (stability && stability->pairs.ok && stability->pairs.vectors.cols() > 0) {
          const double h = 1e-6 * std::max({std::abs(arc_p0), std::abs(arc_p1), std::abs(arc_p1 - arc_p0)});
          scene.apply(arc_parameters(step_parameter + h));
          const Eigen::VectorXd plus = extended_residual(scene.assembler(), state);
          scene.apply(arc_parameters(step_parameter - h));
          const Eigen::VectorXd minus = extended_residual(scene.assembler(), state);
          scene.apply(arc_parameters(step_parameter));
          const Eigen::VectorXd q = stability->pairs.vectors.col(0);
          const Eigen::VectorXd fp = (plus - minus).head(q.size()) / (2.0 * h);
          const double den = q.norm() * fp.norm();
          cr.cosine = den > 0.0 ? std::abs(q.dot(fp)) / den : 0.0;
          cr.eigenvalue = stability->pairs.values[0];
        }
        critical = cr;
        log.info("limit point between steps " + std::to_string(i - 1) + " and " + std::to_string(i) +
                 fmt(": parameter %.8g (parabola through the last three points), dp/ds %+.3g -> "
                     "%+.3g, cosine %.3f",
                     p_turn, arc_previous_tangent, arc_point.tangent_parameter, cr.cosine));
      }
      if (arc_length) {
        arc_previous_tangent = arc_point.tangent_parameter;
        arc_step_start_parameter = step_parameter;
      }

      // --- Record the step ---
      const auto& surf = scene.surface_at(state.x);
      const auto& e = last.energy;
      using EC = physics::EnergyCategory;
      output::StepRecord rec;
      rec.step = static_cast<int>(summary.steps.size());
      rec.parameter = step_parameter;
      rec.energy.bending = e.category(EC::bending);
      rec.energy.gaussian = e.category(EC::gaussian);
      rec.energy.tension = e.category(EC::tension);
      rec.energy.constraint =
          e.category(EC::constraint) + e.category(EC::stabilisation) + e.category(EC::boundary);
      rec.energy.total = e.total;
      rec.area = discretisation::surface_area(surf);
      if (surf.closed()) rec.volume = discretisation::enclosed_volume(surf);
      rec.residual = last.relative_residual;
      rec.newton_iterations = iterations;
      if (c.solver.stability && last.inertia.known())
        rec.negative_eigenvalues = last.inertia.negative;
      if (stability && stability->sample.eigenvalues.size() > 0) {
        const Eigen::VectorXd& ev = stability->sample.eigenvalues;
        rec.smallest_eigenvalues.assign(ev.data(), ev.data() + ev.size());
        rec.min_eigenvalue = ev[0];
      }
      if (critical) summary.critical_points.push_back(*critical);
      rec.measures = compute_measures(scene, state, measures);
      // The negative count of the Hessian the smallest eigenvalues come from, after the
      // stabilisation's re-reference (load stepping; step_stability.h): equal to
      // negative_eigenvalues unless a mode is within the stabilisation's prestress of zero.
      if (stability && c.solver.eigenvalues > 0 && relax_stabilisation && !arc_length &&
          c.solver.update != SolverSettings::Update::normal)
        rec.measures.emplace_back("negative_rereferenced",
                                  static_cast<double>(stability->negative_here));
      // Arc length: the scaled path length s (parameter units) and dp/ds of the arriving
      // secant (a sign change = a limit point).
      if (arc_length) {
        rec.measures.emplace_back("arc_length", arc_point.arc_length);
        rec.measures.emplace_back("arc_dp_ds", arc_point.tangent_parameter);
        // Branch switches done before this point (0: the branch the path started on).
        if (c.continuation.branch_switch)
          rec.measures.emplace_back("branch", static_cast<double>(arc_switches));
      }
      // Multipliers: L = E + lambda_A (A - A0) + lambda_V (V - V0); lambda_A is the tension,
      // the pressure (inside minus outside, work -p V) is -lambda_V.
      if (scene.area_constraint() >= 0)
        rec.measures.emplace_back("tension_multiplier", state.multipliers[scene.area_constraint()]);
      if (scene.volume_constraint() >= 0)
        rec.measures.emplace_back("pressure_multiplier",
                                  -state.multipliers[scene.volume_constraint()]);
      // Local area: max |J - 1|, the mean multiplier lambda (the membrane tension, pN/nm)
      // and its variation over the surface.
      if (scene.has_local_area()) {
        rec.measures.emplace_back("local_area_error", area_error);
        rec.measures.emplace_back("local_area_tension", scene.mean_local_multiplier());
        rec.measures.emplace_back("local_area_tension_spread", scene.local_multiplier_spread());
        rec.measures.emplace_back("local_area_tension_rms", scene.local_multiplier_rms_deviation());
        rec.measures.emplace_back("local_area_updates", static_cast<double>(uzawa));
      }
      if (scene.has_rim_multipliers()) {
        rec.measures.emplace_back("rim_slope_error", rim_error.slope);
        rec.measures.emplace_back("rim_position_error", rim_error.position);
        rec.measures.emplace_back("rim_slope_error_pointwise", rim_error.slope_pointwise);
        rec.measures.emplace_back("rim_slope_multiplier_max", scene.max_slope_multiplier());
        rec.measures.emplace_back("rim_multiplier_updates", static_cast<double>(rim_updates));
      }
      summary.steps.push_back(rec);

      const bool last_step = arc_length ? arc->done() : i + 1 == n_steps;
      if (writes_vtp(i, last_step)) {
        const discretisation::LimitMesh lm = surf.limit_mesh(splits);
        std::vector<output::VtkField> fields;
        if (wants_field(c.output, "displacement")) {
          output::VtkField f{"displacement", 3, {}};
          for (std::size_t v = 0; v < n_display; ++v) {
            const auto id = lm.mesh.vertex(v);
            const Eigen::Vector3d u = lm.mesh.positions[id] - ref_mesh.mesh.positions[id];
            f.values.insert(f.values.end(), {u.x(), u.y(), u.z()});
          }
          fields.push_back(std::move(f));
        }
        if (wants_field(c.output, "H"))
          fields.push_back({"H", 1, std::vector<double>(lm.H.data(), lm.H.data() + lm.H.size())});
        if (wants_field(c.output, "K"))
          fields.push_back({"K", 1, std::vector<double>(lm.K.data(), lm.K.data() + lm.K.size())});
        if (scene.has_H0() && wants_field(c.output, "H0")) fields.push_back({"H0", 1, H0_display()});
        if (wants_field(c.output, "normal")) {
          output::VtkField f{"normal", 3, {}};
          for (Eigen::Index v = 0; v < lm.normals.rows(); ++v)
            f.values.insert(f.values.end(), {lm.normals(v, 0), lm.normals(v, 1), lm.normals(v, 2)});
          fields.push_back(std::move(f));
        }
        if (c.output.modes && stability && stability->pairs.ok) {
          // Mode k on the limit surface: the limit positions are linear in the control points,
          // so limit(x + U_k) - limit(x) is the mode's displacement; scaled to largest |component| 1.
          for (Eigen::Index k = 0; k < stability->pairs.vectors.cols(); ++k) {
            const Eigen::MatrixX3d u =
                solver::mode_displacement(scene.assembler(), stability->pairs.vectors.col(k));
            const discretisation::LimitMesh lk = scene.surface_at(state.x + u).limit_mesh(splits);
            output::VtkField f{"mode_" + std::to_string(k), 3, {}};
            double umax = 0.0;
            for (std::size_t v = 0; v < n_display; ++v) {
              const auto id = lk.mesh.vertex(v);
              const Eigen::Vector3d d = lk.mesh.positions[id] - lm.mesh.positions[id];
              umax = std::max(umax, d.cwiseAbs().maxCoeff());
              f.values.insert(f.values.end(), {d.x(), d.y(), d.z()});
            }
            if (umax > 0.0)
              for (double& x : f.values) x /= umax;
            fields.push_back(std::move(f));
          }
          scene.surface_at(state.x);  // the cached surface back at the state
        }
        char name[64];
        std::snprintf(name, sizeof name, "steps/step_%04d.vtp", rec.step);
        output::write_vtp(settings.out_dir / name, lm.mesh, fields);
        // (arc length: the path length as the time of the series; the parameter turns back)
        pvd.emplace_back(arc_length ? arc_point.arc_length : rec.parameter, name);
        output::write_pvd(settings.out_dir / "result.pvd", pvd);
        if (last_step)
          for (const auto& format : c.output.formats)
            mesh::io::write_mesh((settings.out_dir / ("final." + format)).string(), lm.mesh);
      }
      previous = target;
      previous_stability = std::move(stability);
      if (last_step) {
        summary.status = "converged";
        // Converged, but say where the stabilisation bias was not fully relaxed (a note, not
        // a failure: every step is an equilibrium of the stabilised problem).
        summary.reason = unrelaxed.empty() ? std::string() : unrelaxed.front();
        // Arc length ended by max_steps before `stop`: converged points, say so.
        if (arc_length && !arc->finished())
          summary.reason = arc->message() + (summary.reason.empty() ? "" : "; " + summary.reason);
        if (unrelaxed.size() > 1)
          summary.reason += " (and " + std::to_string(unrelaxed.size() - 1) + " more such notes)";
      }
      write_outputs();
      write_checkpoint(settings.out_dir / kCheckpointFile,
                       Checkpoint{case_text, i + 1, state, summary.steps,
                                  summary.critical_points, scene.local_multiplier_values(),
                                  scene.rim_multiplier_values()});
      log.info(fmt("step %.0f/%.0f  parameter = %.6g  E_bending = %.8g pN nm", double(i + 1),
                   double(total_steps), rec.parameter, rec.energy.bending) +
               fmt("  total = %.8g  residual = %.2e  newton = %.0f", rec.energy.total, rec.residual,
                   iterations) +
               (passes > 0 ? fmt("  (%.0f stabilisation passes)", passes) : std::string()) +
               (scene.has_local_area()
                    ? fmt("  (%.0f Uzawa updates, max |J - 1| %.2e, tension %.4g pN/nm)", uzawa,
                          area_error, scene.mean_local_multiplier())
                    : std::string()) +
               (rec.min_eigenvalue ? fmt("  min eigenvalue %.3e (%.2f s)", *rec.min_eigenvalue,
                                         eigen_seconds)
                                   : std::string()) +
               fmt("  %.2f s", seconds_since(ts)));
      report(true);
      if (!last_step) {
        solving = i + 1;
        settings.stop.throw_if_stopped();
      }
      if (settings.max_steps > 0 && i + 1 >= settings.max_steps && !last_step) {
        summary.status = "failed";
        summary.reason = "stopped after " + std::to_string(i + 1) + " steps (max_steps)";
        write_outputs();
        log.warning(summary.reason);
        result.converged = false;
        return result;
      }
      if (last_step) break;  // (arc length: the loop has no step count of its own)
    }
  } catch (const Interrupted& stop) {
    // Everything of the converged steps is on disk (each was written when it converged);
    // the step being solved is dropped.
    summary.status = "interrupted";
    summary.reason = "interrupted by signal " + std::to_string(stop.reason()) + " during step " +
                     std::to_string(solving) + "; converged steps kept: " +
                     std::to_string(summary.steps.size());
    write_outputs();
    log.warning(summary.reason);
    result.interrupted = true;
    result.stop_reason = stop.reason();
    return result;
  } catch (const ConvergenceError&) {
    throw;
  } catch (const InputError&) {
    throw;  // before any output: nothing to write
  } catch (const std::exception& ex) {
    summary.status = "failed";
    summary.reason = ex.what();
    try {
      write_outputs();
    } catch (...) {
    }
    throw;
  }
  result.converged = true;
  log.info("results written: summary.json, history.csv, result.pvd" +
           fmt(" (%.2f s)", summary.wall_time_s));
  return result;
}

}  // namespace memshell::scene
