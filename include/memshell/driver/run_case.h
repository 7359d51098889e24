#pragma once
// The one integration point between the case file and the solver: run_case() takes a
// validated case and produces the run directory (summary.json, history.csv, result.pvd +
// steps/*.vtp, final meshes). The command line (src/cli/run_command.cpp) only loads the
// case, prepares RunSettings and maps the result to an exit code.
//
// The story of a run (run_case.cpp): set up (mesh, scene, Newton, the path), then for each
// step solve it along the path (path.h: load stepping or arc length, each followed by the
// relaxation passes of relaxation.h), check its stability (stability_check.h), locate the
// critical points since the last step, record it (step_recorder.h), write it
// (step_writer.h, checkpointer.h).
//
// Contract for the implementation (docs/design.md, "Command-line contract"):
//  - checks that need the mesh (validate_case_mesh) run before any solving and throw
//    InputError (exit 2);
//  - each converged step is appended to history.csv and summary.json at once (atomic
//    writes), so a failed or interrupted run keeps what converged;
//  - if Newton does not converge, the summary is written with status "failed" and the
//    reason, and ConvergenceError is thrown (exit 3);
//  - any other failure after the output directory exists writes a "failed" summary first;
//  - a stop (RunSettings::stop) drops the step being solved, rewrites the summary with status
//    "interrupted" and returns (no exception);
//  - after every converged step out_dir/checkpoint.bin is written (checkpoint.h) so that
//    RunSettings::resume can continue from it.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include "memshell/core/log.h"
#include "memshell/core/stop_token.h"
#include "memshell/output/run_writer.h"
#include "memshell/model/case_file.h"
#include "memshell/solver/linear_backend.h"

namespace memshell::driver {

using model::LoadedCase;

/// What a progress display needs, sent after every Newton iteration and every step.
struct RunProgress {
  std::size_t step = 0;         ///< 1-based step being solved
  std::size_t steps = 0;        ///< steps in the run
  double parameter = 0.0;       ///< continuation parameter of that step
  int newton_iteration = 0;     ///< within the current solve
  double relative_residual = 0.0;
  double elapsed_s = 0.0;       ///< since the first solved step
  double eta_s = -1.0;          ///< estimated time to the end (< 0: unknown yet)
  bool step_done = false;       ///< the step has just converged
};

struct RunSettings {
  /// Created by the caller; empty: nothing is written (the processes other than rank 0 of
  /// an MPI run, which solve alongside it).
  std::filesystem::path out_dir;
  int threads = 0;                ///< 0 = all cores (already merged with solver.threads)
  /// Where Newton's factorisations run (solver/linear_backend.h, docs/parallel.md).
  solver::LinearBackend backend = solver::LinearBackend::serial;
  bool quiet = false;             ///< no progress output
  /// Progress display (e.g. the terminal bar of the CLI); empty = none.
  std::function<void(const RunProgress&)> progress;
  /// Earlier run directory to continue, "" = fresh start: its checkpoint.bin (checkpoint.h)
  /// must come from the same case (same overridden table, else InputError "case changed");
  /// the run continues at the step after the last converged one and appends to the same
  /// history/summary. The steps/*.vtp of earlier steps stay in that directory.
  std::filesystem::path resume;
  /// Test hook: stop after this many converged steps in total (0 = no limit): status
  /// "failed", converged = false, checkpoint written (the files an interruption leaves).
  std::size_t max_steps = 0;
  /// Memory budget in bytes (0: 80 % of the physical memory); a larger resource estimate
  /// (resource_estimate.h) refuses the run before any work with InputError.
  double max_memory_bytes = 0;
  /// A self-intersecting input mesh (mesh/io/self_intersections.h) is refused with
  /// MeshError naming the first face pair; true runs it with a warning instead.
  bool allow_self_intersections = false;
  /// Read inside every Newton iteration, line search, arc-length corrector, Lanczos
  /// operation and relaxation pass. On a stop the step being solved is dropped, the summary
  /// is rewritten with status "interrupted" (the outputs of the converged steps are on disk
  /// already) and run_case returns with interrupted = true. The reason is reported as a
  /// signal number (the command line's convention).
  StopToken stop;
};

struct RunResult {
  bool converged = false;
  bool interrupted = false;  ///< stopped by RunSettings::stop (status "interrupted")
  int stop_reason = 0;       ///< the stop's reason (StopToken::reason) when interrupted
  output::RunSummary summary;  ///< what was written to out_dir/summary.json
};

/// Run the case. Returns converged = false (summary written, status "failed") when the run
/// cannot be carried out, e.g. when this build has no solver integration yet.
/// @throws InputError       mesh-dependent validation failed (nothing written)
/// @throws ConvergenceError a step did not converge (summary and converged steps written)
RunResult run_case(const LoadedCase& loaded, const RunSettings& settings, const Log& log);

/// The summary fields known before solving (case, overrides, version), status "failed".
output::RunSummary initial_summary(const LoadedCase& loaded);

}  // namespace memshell::driver
