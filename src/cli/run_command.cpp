// `memshell run CASE.toml [--out DIR] [--set KEY=VALUE]... [--threads N] [--quiet]
// [--resume DIR] [--overwrite] [--axisymmetric] [--backend serial|petsc]`:
// load and validate the case (with overrides), stage the output directory
// (output/run_directory.h: locked, written beside the target and published at the end) and
// hand over to driver::run_case. Validation errors are InputErrors (exit 2, mapped in main).
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <unistd.h>

#include "memshell/cli/commands.h"
#include "memshell/cli/progress_bar.h"
#include "memshell/cli/progress_lines.h"
#include "memshell/cli/stop_signals.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/output/run_directory.h"
#include "memshell/scene/axisymmetric_case.h"
#include "memshell/driver/axisymmetric_run.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "memshell/solver/linear_backend.h"

namespace memshell::cli {

namespace {

namespace fs = std::filesystem;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

bool same_directory(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::equivalent(a, b, ec);
}

/// --backend: petsc needs a build with it; more than one process needs petsc (the serial
/// backend would solve the same run twice, both writing).
solver::LinearBackend backend(const RunOptions& o) {
  if (o.backend != "serial" && o.backend != "petsc")
    throw InputError("unknown backend '" + o.backend + "' (serial, petsc)", "", "--backend");
  if (o.backend == "petsc" && !solver::petsc_available())
    throw InputError("this build has no PETSc backend (configure with MEMSHELL_PETSC=ON; "
                     "docs/parallel.md)", "", "--backend");
  if (o.backend == "serial" && o.processes > 1)
    throw InputError("the serial backend runs in one process, this run has " +
                         std::to_string(o.processes) + " (use --backend petsc)", "", "--backend");
  if (o.backend == "petsc" && o.axisymmetric)
    throw InputError("--axisymmetric solves in one process: not with --backend petsc", "",
                     "--backend");
  return o.backend == "petsc" ? solver::LinearBackend::petsc : solver::LinearBackend::serial;
}

/// A process other than rank 0 of an MPI run: the same solve, no files, no output but
/// warnings (rank 0 prints the same ones).
int run_alongside(const scene::LoadedCase& loaded, driver::RunSettings settings) {
  settings.out_dir.clear();
  settings.quiet = true;
  if (!settings.resume.empty() && !fs::is_directory(settings.resume))
    throw InputError("no run directory to resume", settings.resume.string(), "--resume");
  const StopSignals signals;
  settings.stop = signals.token();
  const driver::RunResult r = driver::run_case(loaded, settings, Log{});
  if (r.interrupted) return StopSignals::exit_code(r.stop_reason);
  return r.converged ? 0 : 1;
}

}  // namespace

int run(const RunOptions& o) {
  const solver::LinearBackend chosen = backend(o);  // (a flag: checked before the case)
  const scene::LoadedCase loaded = scene::load_case(o.case_file, o.set);
  const scene::Case& c = loaded.model;
  // --axisymmetric: the case is mapped (or refused) before the output directory exists.
  std::optional<scene::AxisymmetricCase> axisymmetric;
  if (o.axisymmetric) {
    if (!o.resume.empty())
      throw InputError("--resume is not supported with --axisymmetric", "", "--resume");
    axisymmetric = scene::axisymmetric_case(loaded);
  }

  driver::RunSettings settings;
  settings.backend = chosen;
  // A resumed run writes into the directory it resumes unless --out says otherwise.
  const fs::path target = !o.out_dir.empty()            ? fs::path(o.out_dir)
                          : !o.resume.empty()           ? fs::path(o.resume)
                          : !c.output.directory.empty() ? fs::path(c.output.directory)
                                                        : fs::path("out") / c.name;
  settings.threads = o.threads > 0 ? o.threads : c.solver.threads;
  // "All cores" with several processes on this machine: its cores shared between them,
  // not all of them for each (which would run cores x processes threads); an
  // OMP_NUM_THREADS of the environment is OpenMP's to apply.
  if (settings.threads == 0 && o.local_processes > 1 && std::getenv("OMP_NUM_THREADS") == nullptr)
    settings.threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) /
                                       o.local_processes);
  settings.quiet = o.quiet;
  settings.resume = o.resume;
  settings.max_memory_bytes = o.max_memory_bytes;
  settings.allow_self_intersections = o.allow_self_intersections;
  if (o.rank != 0) return run_alongside(loaded, settings);
  if (!o.resume.empty() && !fs::is_directory(o.resume))
    throw InputError("no run directory to resume", o.resume, "--resume");
  // Resuming into the directory resumed: the new files hold every earlier step (run_case
  // carries them over), so they replace the earlier ones whatever the outcome.
  const bool resume_in_place = !o.resume.empty() && same_directory(o.resume, target);

  output::RunDirectory dir(target);
  settings.out_dir = dir.staging();

  const LogLevel level = o.quiet ? LogLevel::warning : o.verbose ? LogLevel::debug : LogLevel::info;
  // A progress bar only on a terminal, and not with --verbose (every iteration is a line
  // then); elsewhere (pipes, nohup, files) plain lines: the log's line per step and, inside
  // a long step, a progress line per --progress-interval (progress_lines.h).
  std::unique_ptr<ProgressBar> bar;
  std::unique_ptr<ProgressLines> lines;
  if (!o.quiet && !o.verbose && ::isatty(STDERR_FILENO) == 1) {
    bar = std::make_unique<ProgressBar>();
    settings.progress = [b = bar.get()](const driver::RunProgress& p) { b->update(p); };
  } else if (!o.quiet && !o.verbose && o.progress_interval_s >= 0.0) {
    lines = std::make_unique<ProgressLines>(o.progress_interval_s);
    settings.progress = [l = lines.get()](const driver::RunProgress& p) { l->update(p); };
  }
  const Log log = bar ? bar->log_sink(level) : stderr_log(level);
  log.info("memshell run: case '" + c.name + "' (" + o.case_file + "), output in " +
           target.string() + " (written in " + dir.staging().string() + " until the run ends)");
  for (const auto& p : dir.abandoned())
    if (o.resume.empty() || !same_directory(p, o.resume))  // (not the one being resumed)
      log.warning(p.string() + " holds the files of an earlier run into " + target.string() +
                  " that was killed; resume it (--resume " + p.string() + " --out " +
                  target.string() + ") or delete it");

  // Where the files went, said in every outcome's last line.
  auto publish = [&](output::RunOutcome outcome) {
    const bool replace = resume_in_place || o.overwrite;
    const bool had_results = dir.target_holds_results();
    const fs::path where = dir.publish(outcome, replace);
    if (where != target)
      log.warning("the results already in " + target.string() +
                  " are kept; this run's files are in " + where.string());
    else if (had_results && !replace)
      log.info("the earlier results of " + target.string() + " were moved beside it (" +
               target.string() + ".old-<n>; --overwrite deletes them instead)");
    return where;
  };
  const StopSignals signals;
  settings.stop = signals.token();
  try {
    const driver::RunResult r = axisymmetric ? driver::run_axisymmetric(*axisymmetric, settings, log)
                                            : driver::run_case(loaded, settings, log);
    const output::RunOutcome outcome = r.interrupted ? output::RunOutcome::interrupted
                                       : r.converged ? output::RunOutcome::succeeded
                                                     : output::RunOutcome::failed;
    const fs::path where = publish(outcome);
    log.info("results in " + where.string());
    if (r.interrupted) return StopSignals::exit_code(r.stop_reason);
    return r.converged ? 0 : 1;
  } catch (const InputError&) {
    // Rejected before any work (mesh-dependent checks): nothing to keep.
    dir.discard();
    throw;
  } catch (const ConvergenceError& e) {
    const fs::path where = publish(output::RunOutcome::failed);
    throw ConvergenceError(replaced(e.what(), dir.staging().string(), where.string()), e.step(),
                           e.residual());
  } catch (const std::exception&) {
    publish(output::RunOutcome::failed);
    throw;
  }
}

}  // namespace memshell::cli
