// `memshell study convergence CASE.toml --levels A:B [--reference VALUE] --out DIR`:
// runs the case once per refinement level L in A..B (the case with mesh.refine = L, i.e. L
// global Loop subdivisions of the control mesh: the same initial limit surface, four times
// the unknowns per level) and tabulates the final bending energy against dofs and wall time.
// With --reference the error and the observed order p = log2(e_{L-1} / e_L) per level are
// given (h halves per level); without it the differences between levels are used, and the
// order from three successive levels, p = log2(|d_{L-1}| / |d_L|).
// Writes DIR/level_L/ (each run's usual outputs) and DIR/convergence.csv; prints the table.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "memshell/cli/commands.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/output/atomic_file.h"
#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"

namespace memshell::cli {

namespace {

struct LevelResult {
  int level = 0;
  std::size_t dofs = 0;
  double value = 0.0;  ///< final bending energy, pN nm (kB = 2 kappa)
  double seconds = 0.0;
};

std::string number(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

int study_convergence(const ConvergenceStudyOptions& o) {
  const Log log = stderr_log(LogLevel::warning);
  // Every level's case is validated before the first one runs (a bad mesh.refine at the
  // last level must not wait for the runs before it).
  for (int level = o.level_min; level <= o.level_max; ++level)
    scene::load_case(o.case_file, {"mesh.refine=" + std::to_string(level)});

  const std::filesystem::path out(o.out_dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw InputError("cannot create output directory: " + ec.message(), o.out_dir, "--out");

  std::vector<LevelResult> results;
  for (int level = o.level_min; level <= o.level_max; ++level) {
    const scene::LoadedCase loaded =
        scene::load_case(o.case_file, {"mesh.refine=" + std::to_string(level)});
    driver::RunSettings settings;
    settings.out_dir = out / ("level_" + std::to_string(level));
    std::filesystem::create_directories(settings.out_dir, ec);
    settings.quiet = true;
    settings.max_memory_bytes = o.max_memory_bytes;
    std::cerr << "study convergence: level " << level << " -> " << settings.out_dir.string()
              << '\n';
    // A level that does not converge throws ConvergenceError (exit 3) with its own summary
    // written in its directory; the levels before it stay in convergence.csv.
    const driver::RunResult r = driver::run_case(loaded, settings, log);
    if (!r.converged || r.summary.steps.empty())
      throw ConvergenceError("level " + std::to_string(level) + " did not converge: " +
                             r.summary.reason);
    results.push_back({level, r.summary.dofs, r.summary.steps.back().energy.bending,
                       r.summary.wall_time_s});

    std::ostringstream csv;
    csv << "level,dofs,bending_energy,error,order,wall_time_s\n";
    std::ostringstream table;
    table << "level  dofs      bending (pN nm)     error        order  time (s)\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const auto& x = results[i];
      double err = NAN, order = NAN;
      if (o.reference) {
        err = std::abs(x.value - *o.reference);
        if (i >= 1) {
          const double prev = std::abs(results[i - 1].value - *o.reference);
          if (prev > 0 && err > 0) order = std::log2(prev / err);
        }
      } else if (i >= 1) {
        err = std::abs(x.value - results[i - 1].value);
        if (i >= 2) {
          const double prev = std::abs(results[i - 1].value - results[i - 2].value);
          if (prev > 0 && err > 0) order = std::log2(prev / err);
        }
      }
      csv << x.level << ',' << x.dofs << ',' << number(x.value) << ',' << number(err) << ','
          << number(order) << ',' << number(x.seconds) << '\n';
      char line[160];
      std::snprintf(line, sizeof line, "%5d  %-8zu  %-18.10g  %-11.3e  %-5s  %.2f\n", x.level,
                    x.dofs, x.value, std::isfinite(err) ? err : 0.0,
                    std::isfinite(order) ? number(order).substr(0, 5).c_str() : "-", x.seconds);
      table << line;
    }
    output::write_file_atomically(out / "convergence.csv", csv.str());
    if (level == o.level_max) std::cout << table.str();
  }
  std::cout << "error is " << (o.reference ? "|E - reference|" : "|E_L - E_(L-1)|")
            << "; table in " << (out / "convergence.csv").string() << '\n';
  return 0;
}

}  // namespace memshell::cli
