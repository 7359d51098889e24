// `memshell run CASE.toml [--out DIR] [--set KEY=VALUE]... [--threads N] [--quiet]
// [--resume DIR]`:
// load and validate the case (with overrides), create the output directory and hand
// over to scene::run_case. Validation errors are InputErrors (exit 2, mapped in main).
#include <filesystem>
#include <iostream>
#include <memory>

#include <unistd.h>

#include "memshell/cli/commands.h"
#include "memshell/cli/progress_bar.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/run_case.h"

namespace memshell::cli {

int run(const RunOptions& o) {
  const scene::LoadedCase loaded = scene::load_case(o.case_file, o.set);
  const scene::Case& c = loaded.model;

  scene::RunSettings settings;
  // A resumed run writes into the directory it resumes unless --out says otherwise.
  settings.out_dir = !o.out_dir.empty()            ? std::filesystem::path(o.out_dir)
                     : !o.resume.empty()           ? std::filesystem::path(o.resume)
                     : !c.output.directory.empty() ? std::filesystem::path(c.output.directory)
                                                   : std::filesystem::path("out") / c.name;
  settings.threads = o.threads > 0 ? o.threads : c.solver.threads;
  settings.quiet = o.quiet;
  settings.resume = o.resume;
  settings.max_memory_bytes = o.max_memory_bytes;
  if (!o.resume.empty() && !std::filesystem::is_directory(o.resume))
    throw InputError("no run directory to resume", o.resume, "--resume");

  std::error_code ec;
  const bool existed = std::filesystem::exists(settings.out_dir, ec);
  std::filesystem::create_directories(settings.out_dir, ec);
  if (ec || !std::filesystem::is_directory(settings.out_dir))
    throw InputError("cannot create output directory: " + ec.message(), settings.out_dir.string(),
                     "--out");

  const LogLevel level = o.quiet     ? LogLevel::warning
                        : o.verbose ? LogLevel::debug
                                    : LogLevel::info;
  // A progress bar only on a terminal, and not with --verbose (every iteration is a line
  // then); elsewhere (pipes, CI, files) plain lines.
  std::unique_ptr<ProgressBar> bar;
  if (!o.quiet && !o.verbose && ::isatty(STDERR_FILENO) == 1) {
    bar = std::make_unique<ProgressBar>();
    settings.progress = [b = bar.get()](const scene::RunProgress& p) { b->update(p); };
  }
  const Log log = bar ? bar->log_sink(level) : stderr_log(level);
  log.info("memshell run: case '" + c.name + "' (" + o.case_file + "), output in " +
           settings.out_dir.string());
  try {
    const scene::RunResult r = scene::run_case(loaded, settings, log);
    return r.converged ? 0 : 1;
  } catch (const InputError&) {
    // Rejected before any work (mesh-dependent checks): leave no empty directory behind.
    if (!existed && std::filesystem::is_empty(settings.out_dir, ec))
      std::filesystem::remove(settings.out_dir, ec);
    throw;
  }
}

}  // namespace memshell::cli
