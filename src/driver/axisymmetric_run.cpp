#include "memshell/driver/axisymmetric_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/shape_equations.h"
#include "memshell/axisymmetric/solve.h"
#include "memshell/core/error.h"
#include "memshell/driver/axisymmetric_run_output.h"
#include "memshell/output/vtk_writer.h"

namespace memshell::driver {

using scene::AxisymmetricCase;

namespace {

namespace ax = axisymmetric;
using Clock = std::chrono::steady_clock;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return buf;
}

// A step that fails from the previous solution is reached in halves (the flat state at load 0
// is the start of the first step): the built-in guess is flat, and a 25 degree slope or a
// long tether is too far from it for Newton.
ax::Solution advance(const ax::Problem& problem, ax::Load load, const ax::Solution* from,
                     double from_value, double to_value, const ax::SolveOptions& options,
                     int depth) {
  const ax::Problem target = ax::with_load(problem, load, to_value);
  ax::Solution s = from ? ax::solve_axisymmetric(target, *from, options)
                        : ax::solve_axisymmetric(target, options);
  if (s.converged || depth == 0) return s;
  const double mid = 0.5 * (from_value + to_value);
  const ax::Solution half = advance(problem, load, from, from_value, mid, options, depth - 1);
  if (!half.converged) return half;
  return advance(problem, load, &half, mid, to_value, options, depth - 1);
}

/// The run directory's files: summary.json and history.csv after every converged step,
/// steps/step_NNNN.vtp every `every` steps and result.pvd listing them.
class Writer {
 public:
  Writer(const AxisymmetricCase& a, const RunSettings& settings, Clock::time_point t0)
      : a_(a), dir_(settings.out_dir), t0_(t0) {
    summary.status = "failed";
    summary.case_name = a.name;
    summary.case_file = a.file;
    summary.description = a.description;
    summary.overrides = a.overrides;
    summary.active_terms = {"axisymmetric"};
    std::filesystem::create_directories(dir_ / "steps");
  }

  void save() {
    summary.wall_time_s = std::chrono::duration<double>(Clock::now() - t0_).count();
    output::write_summary(dir_ / "summary.json", summary);
    output::write_history(dir_ / "history.csv", summary.steps);
  }

  /// Records a converged step; `surface`: write its .vtp whatever `every` says.
  void step(double parameter, double load, const ax::Solution& s, bool surface) {
    const int k = static_cast<int>(summary.steps.size());
    summary.steps.push_back(axisymmetric_step_record(a_, k, parameter, load, s));
    if (surface || k % a_.every == 0) write_surface(k, s);
    save();
  }

  /// The last step's surface, if `every` skipped it.
  void finish(const ax::Solution& s) {
    const int k = static_cast<int>(summary.steps.size()) - 1;
    if (k >= 0 && (pvd_.empty() || pvd_.back().first != k))
      write_surface(k, s);
  }

  output::RunSummary summary;

 private:
  void write_surface(int k, const ax::Solution& s) {
    char name[32];
    std::snprintf(name, sizeof name, "steps/step_%04d.vtp", k);
    write_axisymmetric_surface(dir_ / name, s, a_.cap_radius > 0.0);
    pvd_.emplace_back(k, name);
    std::vector<std::pair<double, std::string>> entries;
    for (const auto& [i, file] : pvd_) entries.emplace_back(summary.steps[i].parameter, file);
    output::write_pvd(dir_ / "result.pvd", entries);
  }

  const AxisymmetricCase& a_;
  std::filesystem::path dir_;
  Clock::time_point t0_;
  std::vector<std::pair<int, std::string>> pvd_;
};

std::string pinch_sentence(const AxisymmetricCase& a, const ax::Curve& c, double to_load) {
  const ax::CurvePoint& p = c.points.back();
  return "the symmetric branch ends before " + a.parameter_key + " = " +
         num(a.parameter_of(to_load)) + ": the neck closes (" + num(p.neck_radius) + " nm at " +
         num(a.parameter_of(p.load)) + ", zero at " + num(a.parameter_of(c.pinch_load)) +
         " by extrapolation), a pinch-off beyond which no axisymmetric shape exists";
}

/// Why a load step that Newton could not reach fails, found by following the branch from the
/// last converged solution towards the target by arc length: the step's solution (the path
/// got there), or a sentence for the error: the neck closes on the way (the symmetric branch
/// ends: a pinch-off), or the load turns back (a fold that load stepping cannot pass).
/// An interrupt ends the search (neither).
struct StepDiagnosis {
  std::optional<ax::Solution> solution;
  std::string why;
  std::string search;  ///< where the search ended, when it neither reached nor explained it
};

StepDiagnosis diagnose_step(const AxisymmetricCase& a, const ax::Solution* from,
                            double from_load, double to_load, const ax::SolveOptions& options,
                            const RunSettings& settings) {
  ax::ContinuationOptions o;
  o.start = from_load;
  o.stop = to_load;
  o.solve = options;
  o.pinch_radius = a.pinch_radius;
  o.max_points = 400;
  // A step may cross a neck that narrows and widens again, where the shape changes much for
  // a small change of the load: steps up to 1 (the RMS of the scaled state) let the path's
  // step follow the shape, not the load's span (400 points reached only a third of a
  // 3.9 nm step of the coat radius past a 0.15 nm neck with the default 1/10 of the span).
  o.max_step = 1.0;
  StepDiagnosis d;
  ax::Curve c;
  try {
    const ax::PointCallback go_on = [&](const ax::CurvePoint&, const ax::Solution&) {
      return !settings.stop.stop_requested();
    };
    c = from ? ax::trace_load(a.problem, a.load, *from, o, go_on)
             : ax::trace_load(a.problem, a.load, o, go_on);
  } catch (const ConvergenceError&) {
    return d;
  }
  if (c.stopped) return d;
  // For the message if the search fails too: how far it got.
  const double reached = a.parameter_of(c.points.back().load);
  d.search = "the arc-length search from " + num(a.parameter_of(from_load)) + " reached " +
             num(reached) + " (" + std::to_string(c.points.size()) + " points; " + c.reason + ")";
  // A path that reaches the value round folds is not what load stepping asked for: the
  // state would snap there; the fold is reported.
  if (c.reached_stop && c.limit_points.empty()) {
    d.solution = c.last;
  } else if (c.pinched) {
    d.why = pinch_sentence(a, c, to_load);
  } else if (!c.limit_points.empty()) {
    const double turn = c.points[static_cast<std::size_t>(c.limit_points.front())].load;
    d.why = "the symmetric branch folds at " + a.parameter_key + " = " +
            num(a.parameter_of(turn)) +
            " (the parameter turns back there), which load stepping cannot pass; "
            "continuation.method = \"arc_length\" follows it";
  }
  return d;
}

RunResult interrupted(Writer& w, const RunSettings& settings, const std::string& where) {
  RunResult result;
  w.summary.status = "interrupted";
  w.summary.reason = "stopped " + where;
  result.interrupted = true;
  result.stop_reason = settings.stop.reason();
  w.save();
  result.summary = w.summary;
  return result;
}

[[noreturn]] void fail(Writer& w, const RunSettings& settings, const std::string& reason, int step,
                       double residual) {
  w.summary.reason = reason;
  w.save();
  throw ConvergenceError(reason + "; the converged steps are in " + settings.out_dir.string(),
                         step, residual);
}

RunResult load_stepping(const AxisymmetricCase& a, const RunSettings& settings, const Log& log,
                        Writer& w) {
  ax::SolveOptions options;
  options.tolerance = a.tolerance;
  ax::Solution previous;
  double previous_load = 0.0;
  const std::size_t n = a.loads.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (settings.stop.stop_requested())
      return interrupted(w, settings, "before step " + std::to_string(k));
    // From the flat state, halving reaches a 25 degree slope or a long tether; from a
    // converged step, arc length (diagnose_step) follows the branch better than more halving.
    const ax::Solution* from = k == 0 ? nullptr : &previous;
    ax::Solution s =
        advance(a.problem, a.load, from, previous_load, a.loads[k], options, from ? 2 : 6);
    if (!s.converged) {
      log.info("step " + std::to_string(k) + " did not converge by load stepping; following the "
               "branch towards it by arc length");
      StepDiagnosis d = diagnose_step(a, from, previous_load, a.loads[k], options, settings);
      if (settings.stop.stop_requested())
        return interrupted(w, settings, "in step " + std::to_string(k));
      if (d.solution) {
        s = std::move(*d.solution);
      } else {
        const std::string reason =
            d.why.empty() ? "the axisymmetric solve at step " + std::to_string(k) +
                                " (parameter " + num(a.parameters[k]) +
                                ") did not converge: " + s.reason +
                                (d.search.empty() ? "" : "; " + d.search)
                          : d.why + " (step " + std::to_string(k) + ")";
        if (k > 0) w.finish(previous);  // the last converged step's surface
        fail(w, settings, reason, static_cast<int>(k), s.max_error);
      }
    }
    w.step(a.parameters[k], a.loads[k], s, k + 1 == n);
    log.info("step " + std::to_string(k) + ": parameter " + num(a.parameters[k]) + ", energy " +
             num(s.total_energy) + " pN nm, " + std::to_string(s.nodes) + " nodes");
    previous = std::move(s);
    previous_load = a.loads[k];
  }
  RunResult result;
  w.summary.status = "converged";
  result.converged = true;
  w.save();
  result.summary = w.summary;
  return result;
}

// continuation.method = "arc_length": the library's pseudo-arc-length path from the first
// value (reached by load stepping from the flat state) to the last, a step per point. The
// steps of [continuation.arc_length] are in the parameter's units; the 1D metric's load entry
// is the scaled load, so they are multiplied by the mean |d load / d parameter| over the path
// (scaled; exact where the load is linear in the parameter). `scale` has no 1D counterpart:
// the 1D metric weighs the shape by the RMS of its scaled state (continuation.h).
RunResult arc_length(const AxisymmetricCase& a, const RunSettings& settings, const Log& log,
                     Writer& w) {
  ax::SolveOptions options;
  options.tolerance = a.tolerance;
  const double l0 = a.loads.front(), l1 = a.loads.back();
  const double p0 = a.parameters.front(), p1 = a.parameters.back();
  const ax::Solution first = advance(a.problem, a.load, nullptr, 0.0, l0, options, 6);
  if (!first.converged)
    fail(w, settings,
         "the axisymmetric solve at the start of the path (parameter " + num(p0) +
             ") did not converge: " + first.reason,
         0, first.max_error);
  const ax::ScaledProblem sp = ax::scale_problem(ax::with_load(a.problem, a.load, l0), a.load);
  const double rate = std::abs(ax::to_scaled_load(sp, l1) - ax::to_scaled_load(sp, l0)) /
                      std::abs(p1 - p0);
  ax::ContinuationOptions o;
  o.start = l0;
  o.stop = l1;
  o.step = a.arc.initial_step * rate;
  o.min_step = a.arc.min_step * rate;
  o.max_step = a.arc.max_step * rate;
  o.max_points = a.arc.max_steps + 1;
  o.pinch_radius = a.pinch_radius;
  o.solve = options;
  if (a.arc.scale > 0.0)
    log.warning("--axisymmetric: continuation.arc_length.scale has no 1D counterpart (the 1D "
                "metric weighs the shape by its scaled state); it is not used");
  bool stop = false;
  const auto on_point = [&](const ax::CurvePoint& c, const ax::Solution& s) {
    w.step(a.parameter_of(c.load), c.load, s, false);
    log.info("point " + std::to_string(w.summary.steps.size() - 1) + ": parameter " +
             num(a.parameter_of(c.load)) + ", energy " + num(s.total_energy) + " pN nm, " +
             std::to_string(s.nodes) + " nodes");
    stop = settings.stop.stop_requested();
    return !stop;
  };
  ax::Curve c;
  try {
    c = ax::trace_load(a.problem, a.load, first, o, on_point);
  } catch (const ConvergenceError& e) {
    fail(w, settings, std::string("the arc-length path did not start: ") + e.what(), 0,
         e.residual());
  }
  for (int i : c.limit_points) {
    // The sampled turning point (located = false): a parabola through it and its neighbours
    // in the path's length moves it away on coarse steps (the length is mostly the shape's),
    // by 0.13 nm on the budding fold, where the sampled point is within 0.01 nm.
    output::CriticalPointRecord r;
    r.step = i;
    r.parameter = a.parameter_of(c.points[static_cast<std::size_t>(i)].load);
    r.type = "limit_point";
    w.summary.critical_points.push_back(r);
    log.info("limit point at point " + std::to_string(i) + ": " + a.parameter_key + " = " +
             num(r.parameter) + " (the parameter turns back)");
  }
  w.finish(c.last);
  if (stop) return interrupted(w, settings, "after point " + std::to_string(c.points.size() - 1));
  const int last = static_cast<int>(c.points.size()) - 1;
  if (c.pinched) fail(w, settings, pinch_sentence(a, c, l1), last, c.last.max_error);
  if (!c.reached_stop && c.reason != "max_points reached")
    fail(w, settings,
         "the arc-length path stopped after " + std::to_string(last) + " points: " + c.reason,
         last, c.last.max_error);
  RunResult result;
  w.summary.status = "converged";
  if (!c.reached_stop)
    w.summary.reason = "continuation.arc_length.max_steps = " + std::to_string(a.arc.max_steps) +
                       " points reached before stop = " + num(p1);
  result.converged = true;
  w.save();
  result.summary = w.summary;
  return result;
}

}  // namespace

RunResult run_axisymmetric(const AxisymmetricCase& a, const RunSettings& settings, const Log& log) {
  Writer w(a, settings, Clock::now());
  if (!a.skipped_measures.empty()) {
    std::string names;
    for (const auto& n : a.skipped_measures) names += (names.empty() ? "" : ", ") + n;
    log.warning("--axisymmetric: no 1D counterpart for the measure(s) " + names +
                "; they are left out of history.csv");
  }
  return a.arc_length ? arc_length(a, settings, log, w) : load_stepping(a, settings, log, w);
}

}  // namespace memshell::driver
