// run_case: case -> Scene -> continuation of Newton solves -> outputs (run_case.h).
//
// The spine (deal.II style): set up once (mesh, scene, Newton, the path), then for every
// step solve it along the path, check its stability, locate the critical points since the
// last step, record it and write it (summary.json, history.csv, the .vtp and the checkpoint
// rewritten at once, atomically). A failed step writes status "failed" with the reason and
// throws ConvergenceError (exit 3); the converged steps stay. A stop (RunSettings::stop, set
// by the command line's signal handler) is read inside every Newton iteration, line search,
// corrector, relaxation pass and Lanczos operation: the Interrupted it throws unwinds to
// here, where the outputs of the last converged step are already on disk; only the summary
// is rewritten, with status "interrupted".
#include "memshell/driver/run_case.h"

#include <omp.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "memshell/core/error.h"
#include "memshell/driver/arc_length_path.h"
#include "memshell/driver/checkpointer.h"
#include "memshell/driver/load_stepping_path.h"
#include "memshell/driver/progress_report.h"
#include "memshell/driver/run_setup.h"
#include "memshell/driver/stability_check.h"
#include "memshell/driver/step_recorder.h"
#include "memshell/driver/step_writer.h"
#include "memshell/scene/measures.h"

namespace memshell::driver {

namespace {

using Clock = std::chrono::steady_clock;

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Everything a run's steps work with, built once by set_up().
struct Run {
  const model::LoadedCase& loaded;
  const RunSettings& settings;
  const Log& log;
  Clock::time_point t0;
  output::RunSummary& summary;
  const Checkpointer& checkpointer;
  std::vector<model::Case> step_cases;
  std::vector<model::Measure> measures;
  std::size_t solving = 0;  ///< the step being solved (for the interrupted summary)
  std::vector<std::string> notes;  ///< steps whose relaxation did not finish
  void write_summary() { driver::write_summary(settings.out_dir, summary, seconds_since(t0)); }
};

/// The summary of a run that ends early (failed, interrupted, max_steps), written.
void end_run(Run& run, const std::string& status, const std::string& reason) {
  run.summary.status = status;
  run.summary.reason = reason;
  run.write_summary();
  run.log.warning(reason);
}

/// Converged: the first note of a relaxation that did not finish (a note, not a failure:
/// every step is an equilibrium of the stabilised problem), after the path's own.
std::string converged_reason(const std::vector<std::string>& notes, const std::string& path) {
  std::string reason = notes.empty() ? std::string() : notes.front();
  if (!path.empty()) reason = path + (reason.empty() ? "" : "; " + reason);
  if (notes.size() > 1) reason += " (and " + std::to_string(notes.size() - 1) + " more such notes)";
  return reason;
}

/// Any other failure after the output directory exists: a "failed" summary, if it can be
/// written.
void write_failed_summary(Run& run, const std::string& reason) {
  run.summary.status = "failed";
  run.summary.reason = reason;
  try {
    run.write_summary();
  } catch (...) {
  }
}

/// Continue the run of `resume` (RunSettings::resume) exactly where the uninterrupted run
/// would be: its state, multiplier fields, ramp origin and stabilisation reference (the
/// converged x); the new directory is complete from the start (the earlier steps' files and
/// the checkpoint to resume from again). Returns the first step to solve.
std::size_t resume_run(Run& run, Solvers& s, Path& path, StepWriter& writer,
                       const scene::Checkpoint& resume, assembly::State& state) {
  const RunSettings& settings = run.settings;
  Checkpointer::restore(*s.scene, resume, settings.resume / scene::kCheckpointFile);
  const std::size_t first = resume.next_step, n_steps = run.step_cases.size();
  run.summary.steps = resume.records;
  run.summary.critical_points = resume.critical_points;
  run.log.info("resuming at step " + std::to_string(first) + " of " + std::to_string(n_steps) +
               " from " + settings.resume.string());
  state = resume.state;
  writer.carry_over_steps(settings.resume, first);
  run.checkpointer.write(resume);
  if (first > 0) {
    path.resume_after(first);
    s.relaxation->set_reference(state.x);
  }
  if (first == n_steps) {
    writer.carry_over_final(settings.resume);
    run.summary.status = "converged";
    run.summary.reason = "";
    run.write_summary();
  }
  return first;
}

/// One line per converged step.
void log_step(const Log& log, const scene::Scene& scene, const output::StepRecord& rec,
              const StepSolution& step, std::size_t total, std::size_t i, double eigen_seconds,
              double seconds) {
  const RelaxationReport& r = step.relaxation;
  log.info(fmt("step %.0f/%.0f  parameter = %.6g  E_bending = %.8g pN nm", double(i + 1),
               double(total), rec.parameter, rec.energy.bending) +
           fmt("  total = %.8g  residual = %.2e  newton = %.0f", rec.energy.total, rec.residual,
               rec.newton_iterations) +
           (r.rereferences > 0 ? fmt("  (%.0f stabilisation passes)", r.rereferences)
                               : std::string()) +
           (scene.has_local_area()
                ? fmt("  (%.0f Uzawa updates, max |J - 1| %.2e, tension %.4g pN/nm)",
                      r.area_updates, r.area_error, scene.local_area_field()->mean())
                : std::string()) +
           (rec.min_eigenvalue
                ? fmt("  min eigenvalue %.3e (%.2f s)", *rec.min_eigenvalue, eigen_seconds)
                : std::string()) +
           fmt("  %.2f s", seconds));
}

/// Solve, check, record and write step i. Returns true when it was the last.
bool run_step(Run& run, Solvers& s, Path& path, StepWriter& writer, StabilityCheck& check,
              ProgressReport& progress, assembly::State& state,
              std::optional<scene::StateStability>& previous, std::size_t i) {
  const auto ts = Clock::now();
  run.solving = i;
  run.settings.stop.throw_if_stopped();
  path.begin_step(i, state);
  progress.begin(i, path.parameter_shown(i));
  StepSolution step;
  try {
    step = path.solve(i, state);
  } catch (const StepFailed& failed) {
    end_run(run, "failed", failed.what());
    throw ConvergenceError(run.summary.reason + " (" + std::to_string(run.summary.steps.size()) +
                               " converged steps kept in " + run.settings.out_dir.string() + ")",
                           static_cast<int>(i), failed.residual());
  }
  run.notes.insert(run.notes.end(), step.relaxation.notes.begin(), step.relaxation.notes.end());
  std::optional<scene::StateStability> stability =
      check.analyse(i, state, step.parameter, step.last);
  const std::size_t index = run.summary.steps.size();
  path.after_stability(i, state, step, stability, previous, index, check);
  if (step.critical) run.summary.critical_points.push_back(*step.critical);
  run.summary.steps.push_back(
      record_step(*s.scene, run.loaded.model, state, step, stability, run.measures, index));
  const bool last = path.last_step(i);
  writer.write(i, state, stability, static_cast<int>(index), step.series_time, last);
  previous = std::move(stability);
  if (last) {
    run.summary.status = "converged";
    run.summary.reason = converged_reason(run.notes, path.end_note());
  }
  run.write_summary();
  run.checkpointer.write(i + 1, state, run.summary, *s.scene);
  log_step(run.log, *s.scene, run.summary.steps.back(), step, path.total_steps(), i,
           check.seconds(), seconds_since(ts));
  progress.done();
  return last;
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
  RunResult result;
  result.summary = initial_summary(loaded);
  const Checkpointer checkpointer(loaded, settings.out_dir);
  Run run{loaded, settings, log, Clock::now(), result.summary, checkpointer, {}, {}};
  // Before any work: the checkpoint to resume, the mesh and the checks that need it.
  const std::optional<scene::Checkpoint> resume = checkpointer.read(settings.resume);
  const mesh::TriangleMesh mesh = prepare_mesh(loaded.model, settings, log, result.summary);
  run.step_cases = step_cases(loaded);
  if (is_arc_length(loaded.model)) ArcLengthPath::check_supported(loaded.model, resume.has_value());
  run.measures = scene::supported_measures(loaded.model, log);
  if (settings.threads > 0) omp_set_num_threads(settings.threads);
  try {
    Solvers s = make_solvers(loaded, run.step_cases, mesh, settings, log, result.summary);
    std::unique_ptr<Path> path = make_path(loaded, run.step_cases, s, log);
    assembly::State state = s.scene->initial_state();
    StepWriter writer(*s.scene, loaded.model, settings.out_dir, state.x);
    std::size_t first = 0;
    if (resume) first = resume_run(run, s, *path, writer, *resume, state);
    StabilityCheck check(*s.scene, loaded.model, settings.stop, log);
    if (s.gauge) check.set_gauge(s.gauge.get(), s.newton.get());
    ProgressReport progress(settings, path->total_steps(), first, *s.newton);
    std::optional<scene::StateStability> previous;
    for (std::size_t i = first; is_arc_length(loaded.model) || i < path->total_steps(); ++i) {
      if (run_step(run, s, *path, writer, check, progress, state, previous, i)) break;
      run.solving = i + 1;
      settings.stop.throw_if_stopped();
      if (settings.max_steps > 0 && i + 1 >= settings.max_steps) {
        end_run(run, "failed", "stopped after " + std::to_string(i + 1) + " steps (max_steps)");
        return result;
      }
    }
  } catch (const Interrupted& stop) {
    // Everything of the converged steps is on disk (each was written when it converged);
    // the step being solved is dropped.
    end_run(run, "interrupted",
            "interrupted by signal " + std::to_string(stop.reason()) + " during step " +
                std::to_string(run.solving) + "; converged steps kept: " +
                std::to_string(result.summary.steps.size()));
    result.interrupted = true;
    result.stop_reason = stop.reason();
    return result;
  } catch (const ConvergenceError&) {
    throw;
  } catch (const InputError&) {
    throw;  // before any output: nothing to write
  } catch (const std::exception& ex) {
    write_failed_summary(run, ex.what());
    throw;
  }
  result.converged = true;
  log.info("results written: summary.json, history.csv, result.pvd" +
           fmt(" (%.2f s)", result.summary.wall_time_s));
  return result;
}

}  // namespace memshell::driver
