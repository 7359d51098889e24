#include "memshell/solver/load_stepping.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace memshell::solver {

namespace {
std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
}  // namespace

LoadSteppingResult ramp_parameter(NewtonSolver& newton, assembly::State& state,
                                  const LoadSteppingOptions& o, const SetParameter& set_parameter,
                                  const OnConverged& on_converged, const Log& log) {
  LoadSteppingResult result;
  const double span = o.end - o.start;
  const double direction = span >= 0.0 ? 1.0 : -1.0;
  const double max_step = o.max_step > 0.0 ? o.max_step : std::abs(span);
  double p = o.start;
  result.parameter = p;

  assembly::State previous = state;  // converged state before the current one
  bool have_previous = false;
  double last_dp = 0.0;

  auto accept = [&](double param, NewtonResult&& nr, int cutbacks) {
    LoadStep step;
    step.parameter = param;
    step.newton = std::move(nr);
    step.cutbacks = cutbacks;
    result.total_newton_iterations += step.newton.iterations;
    result.parameter = param;
    if (on_converged) on_converged(step, state);
    result.steps.push_back(std::move(step));
  };

  if (o.solve_at_start) {
    assembly::State trial = state;
    if (set_parameter) set_parameter(p, trial);
    NewtonResult nr = newton.solve(trial);
    if (!nr.converged()) {
      result.failure = nr.status;
      result.message = "no equilibrium at the start parameter " + fmt("%g", p) + ": " + nr.message;
      log.warning("load stepping: " + result.message);
      return result;
    }
    state = trial;
    log.info(fmt("load step  p = %.6g  converged in %g Newton iterations", p, nr.iterations));
    accept(p, std::move(nr), 0);
  }

  double dp = std::min(std::abs(o.initial_step), max_step);
  int cutbacks = 0;
  NewtonStatus last_failure = NewtonStatus::converged;
  std::string last_message;
  for (int count = 0; direction * (o.end - p) > 1e-14 * std::max(1.0, std::abs(span)); ++count) {
    if (count >= o.max_steps) {
      result.failure = NewtonStatus::max_iterations;
      result.message = "load stepping stopped after " + std::to_string(o.max_steps) + " attempts";
      log.warning("load stepping: " + result.message);
      return result;
    }
    const double step = std::min(dp, direction * (o.end - p));  // do not overshoot end
    const double p_next = p + direction * step;
    assembly::State trial = state;
    if (set_parameter) set_parameter(p_next, trial);
    if (o.extrapolate && have_previous && last_dp != 0.0) {
      const double ratio = step / last_dp;
      assembly::State predicted = state;
      predicted.x = state.x + ratio * (state.x - previous.x);
      if (previous.multipliers.size() == state.multipliers.size())
        predicted.multipliers = state.multipliers + ratio * (state.multipliers - previous.multipliers);
      if (set_parameter) set_parameter(p_next, predicted);
      // Keep the secant prediction only where it helps (header comment).
      const double r_predicted = newton.residual_norm(predicted);
      const double r_plain = newton.residual_norm(trial);
      if (std::isfinite(r_predicted) && r_predicted < r_plain) trial = std::move(predicted);
      else log.info(fmt("load step  p = %.6g: secant predictor rejected (|F| %.3g > %.3g)", p_next,
                        r_predicted, r_plain));
    }
    NewtonResult nr = newton.solve(trial);
    if (nr.converged()) {
      previous = state;
      have_previous = true;
      state = trial;
      last_dp = step;
      p = p_next;
      const int its = nr.iterations;
      log.info(fmt("load step  p = %.6g  dp = %.3g  converged in %g Newton iterations", p, step, its));
      accept(p, std::move(nr), cutbacks);
      cutbacks = 0;
      if (its <= o.easy_iterations) dp = std::min(dp * o.growth, max_step);
      continue;
    }
    // Cut back and retry from the last converged state.
    ++result.failed_attempts;
    ++cutbacks;
    last_failure = nr.status;
    last_message = nr.message;
    dp = step * o.cutback;
    log.warning(fmt("load step to p = %.6g failed (", p_next) + to_string(nr.status) +
                fmt("); cutting back to dp = %.3g", dp));
    if (dp < o.min_step) {
      result.failure = last_failure;
      result.message = fmt("step size %.3g below the minimum %.3g at p = %.6g", dp, o.min_step, p) +
                       "; last Newton failure: " + to_string(last_failure) + " (" + last_message + ")";
      log.warning("load stepping: " + result.message);
      return result;
    }
  }
  result.completed = true;
  result.failure = NewtonStatus::converged;
  result.message = "reached p = " + fmt("%g", p) + " in " + std::to_string(result.steps.size()) + " steps";
  return result;
}

}  // namespace memshell::solver
