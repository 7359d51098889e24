#include "memshell/solver/arc_length.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "memshell/solver/kkt_solver.h"

namespace memshell::solver {

namespace {

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

/// The extra equation of the extended system (header comment): the pseudo-arc-length
/// hyperplane N = t_u^T (u - u0) / theta^2 + t_p (p - p0) - ds, or p = p0 (fixed_p, the
/// end point).
struct Hyperplane {
  Eigen::VectorXd u0, tu;  // free dofs of the last converged point, tangent (nm per s)
  double p0 = 0.0, tp = 0.0, ds = 0.0, theta2 = 1.0;
  bool fixed_p = false;
  double value(const Eigen::VectorXd& u, double p) const {
    if (fixed_p) return p - p0;
    return tu.dot(u - u0) / theta2 + tp * (p - p0) - ds;
  }
};

struct Correction {
  bool ok = false;
  NewtonStatus status = NewtonStatus::converged;
  std::string message;
  int iterations = 0;
  double residual = 0.0, relative_residual = 0.0;
  /// ||F|| / F_ref at the start of the correction (relaxation passes stop on it).
  double start_relative = 0.0;
  assembly::EnergyReport energy;
  Eigen::VectorXd constraint_values;
  ConstrainedInertia inertia;
  int reduced_negative = -1;  // neg(Z^T K Z) of the last factorisation
  double linear_residual = 0.0;  // relative residual of the last bordered solve
};

}  // namespace

/// Newton on the extended system F = 0, N = 0 by bordering (header comment).
class ArcLengthCorrector {
 public:
  ArcLengthCorrector(NewtonSolver& newton, const SetParameter& set_parameter, double h)
      : a_(newton.assembler()),
        o_(newton.options()),
        set_(set_parameter),
        h_(h),
        kkt_(a_.pattern(), 0, {}, o_.backend),
        values_(a_.make_values()),
        side_(a_.make_values()) {}

  /// The problem at p with state s's prescribed values.
  void at(double p, assembly::State& s) const {
    if (set_) set_(p, s);
    a_.apply_fixed(s.x);
  }

  /// Stacked residual [dE/du + C lambda ; G - G0] of s from assembled values v.
  Eigen::VectorXd residual(const assembly::State& s, const assembly::SystemValues& v) const {
    const int n = a_.free_dof_count(), m = a_.constraint_count();
    Eigen::VectorXd r(n + m);
    r.head(n) = v.gradient;
    for (int k = 0; k < m; ++k) {
      r.head(n) += s.multipliers[k] * v.constraint_gradients.col(k);
      r[n + k] = v.constraint_values[k] - a_.constraint_target(k);
    }
    return r;
  }

  /// dF/dp at fixed free dofs by a central difference (header comment); leaves the problem
  /// set to p.
  Eigen::VectorXd dF_dp(const assembly::State& s, double p) {
    assembly::State t = s;
    at(p + h_, t);
    a_.assemble(t, assembly::AssemblyRequest{true, false}, side_);
    Eigen::VectorXd plus = residual(t, side_);
    t = s;
    at(p - h_, t);
    a_.assemble(t, assembly::AssemblyRequest{true, false}, side_);
    const Eigen::VectorXd minus = residual(t, side_);
    t = s;
    at(p, t);
    return (plus - minus) / (2.0 * h_);
  }

  /// Solve J [b] = -[rhs] (one column) at state s (values_ assembled there).
  KktColumns solve(const Eigen::MatrixXd& rhs) {
    const int n = a_.free_dof_count(), m = a_.constraint_count();
    return kkt_.solve_columns(values_.hessian, values_.constraint_gradients, rhs.topRows(n),
                              rhs.bottomRows(m), o_.linear.singular_tolerance);
  }

  /// Assemble everything at s (the problem already at its parameter).
  bool assemble(const assembly::State& s) {
    a_.assemble(s, assembly::AssemblyRequest{true, true}, values_);
    return std::isfinite(values_.energy.total) && values_.gradient.allFinite() &&
           values_.constraint_values.allFinite() && values_.constraint_gradients.allFinite() &&
           values_.hessian.allFinite();
  }

  /// Correct (s, p) onto F = 0 on the hyperplane. On failure s and p hold the last iterate
  /// (the caller restores its converged point).
  Correction correct(assembly::State& s, double& p, const Hyperplane& plane, int max_iterations) {
    Correction c;
    const int n = a_.free_dof_count(), m = a_.constraint_count();
    auto fail = [&](NewtonStatus st, std::string msg) {
      c.ok = false;
      c.status = st;
      c.message = std::move(msg);
      return c;
    };
    if (s.multipliers.size() != m) s.multipliers = Eigen::VectorXd::Zero(m);
    at(p, s);
    if (!s.x.allFinite() || !assemble(s)) return fail(NewtonStatus::nan_detected, "non-finite predictor");
    Eigen::VectorXd r = residual(s, values_);
    double norm = r.norm();
    const double ref = std::max({norm, o_.residual_scale, values_.force_scale,
                                 std::numeric_limits<double>::min()});
    c.start_relative = norm / ref;
    for (int it = 0;; ++it) {
      c.iterations = it;
      c.residual = norm;
      c.relative_residual = norm / ref;
      c.energy = values_.energy;
      c.constraint_values = values_.constraint_values;
      if (norm <= o_.tolerance * ref || norm <= o_.absolute_tolerance) {
        c.ok = true;
        c.message = "converged in " + std::to_string(it) + " corrector iterations";
        if (o_.compute_inertia)
          c.inertia = kkt_.constrained_inertia(values_.hessian, values_.constraint_gradients);
        return c;
      }
      if (norm > o_.divergence_factor * ref)
        return fail(NewtonStatus::diverged, fmt("residual %.3g exceeds %.3g x reference %.3g", norm,
                                                o_.divergence_factor, ref));
      if (it >= max_iterations)
        return fail(NewtonStatus::max_iterations,
                    "no convergence in " + std::to_string(max_iterations) +
                        fmt(" corrector iterations (relative residual %.3g)", norm / ref));
      // A stop unwinds to the caller's converged point (s is only the corrector's iterate).
      o_.stop.throw_if_stopped();
      Eigen::MatrixXd rhs(n + m, 2);
      rhs.col(0) = r;
      rhs.col(1) = dF_dp(s, p);
      const KktColumns sol = solve(rhs);
      if (!sol.ok)
        return fail(NewtonStatus::singular, "KKT matrix " + sol.failure + " at corrector iteration " +
                                                std::to_string(it) +
                                                " (on a limit or bifurcation point)");
      c.reduced_negative = sol.reduced_negative;
      c.linear_residual = sol.relative_residual;
      // Bordering: dy = a + dp b with a = -J^{-1} F, b = -J^{-1} F_p (header comment).
      const Eigen::VectorXd u = a_.gather_free(s.x);
      const auto a_u = sol.dx.col(0), b_u = sol.dx.col(1);
      double dp = 0.0;
      if (plane.fixed_p) {
        dp = -(p - plane.p0);
      } else {
        const double tb = plane.tu.dot(b_u) / plane.theta2;
        const double denom = tb + plane.tp;
        const double size = std::abs(tb) + std::abs(plane.tp);
        if (!(std::abs(denom) > 1e-12 * size))
          return fail(NewtonStatus::singular,
                      "bordered system singular at corrector iteration " + std::to_string(it) +
                          fmt(" (t^T dy/dp = %.3g: a bifurcation point or a tangent across the path)",
                              denom));
        dp = -(plane.value(u, p) + plane.tu.dot(a_u) / plane.theta2) / denom;
      }
      const Eigen::VectorXd du = a_u + dp * b_u;
      const Eigen::VectorXd dl = m > 0 ? Eigen::VectorXd(sol.dlambda.col(0) + dp * sol.dlambda.col(1))
                                       : Eigen::VectorXd();
      if (!du.allFinite() || !std::isfinite(dp) || !dl.allFinite())
        return fail(NewtonStatus::nan_detected, "non-finite corrector step at iteration " + std::to_string(it));
      // Backtracking on ||F|| (root finding: Armijo on the residual norm, as NewtonSolver
      // without inertia control).
      double alpha = 1.0;
      bool accepted = false;
      assembly::State trial = s;
      double p_trial = p;
      for (; alpha >= 1.0 / 64.0; alpha *= 0.5) {
        o_.stop.throw_if_stopped();
        trial.x = s.x;
        a_.add_to_free(du, alpha, trial.x);
        if (m > 0) trial.multipliers = s.multipliers + alpha * dl;
        p_trial = p + alpha * dp;
        at(p_trial, trial);
        a_.assemble(trial, assembly::AssemblyRequest{true, false}, side_);
        if (!std::isfinite(side_.energy.total) || !side_.gradient.allFinite() ||
            !side_.constraint_values.allFinite())
          continue;
        if (residual(trial, side_).norm() <= (1.0 - 1e-4 * alpha) * norm) {
          accepted = true;
          break;
        }
      }
      if (!accepted)
        return fail(NewtonStatus::line_search_failed,
                    "no decrease of the residual at corrector iteration " + std::to_string(it) +
                        fmt(" (step length down to 1/64; relative residual %.3g, linear solve "
                            "residual %.2g, reduced Hessian negative eigenvalues %.0f)",
                            norm / ref, c.linear_residual, c.reduced_negative));
      s = std::move(trial);
      p = p_trial;
      if (!assemble(s))
        return fail(NewtonStatus::nan_detected,
                    "non-finite Hessian after corrector iteration " + std::to_string(it));
      r = residual(s, values_);
      norm = r.norm();
    }
  }

 private:
  const assembly::Assembler& a_;
  NewtonOptions o_;
  const SetParameter& set_;
  double h_;
  KktSolver kkt_;
  assembly::SystemValues values_, side_;
};

namespace {

NewtonResult as_newton_result(const Correction& c) {
  NewtonResult r;
  r.status = NewtonStatus::converged;
  r.message = c.message;
  r.iterations = c.iterations;
  r.residual = c.residual;
  r.relative_residual = c.relative_residual;
  r.inertia = c.inertia;
  r.energy = c.energy;
  r.constraint_values = c.constraint_values;
  return r;
}

/// The relaxation of the converged point (s, p) on `plane` (header comment): the caller's
/// passes, each re-solved by the corrector on the same hyperplane.
RelaxedPoint relax_point(ArcLengthCorrector& corrector, const ArcRelaxation& relax,
                         int max_iterations, const Hyperplane& plane, assembly::State& s,
                         double& p) {
  if (!relax) return {};
  double p_before = p;
  RelaxationPasses passes;
  passes.solve = [&](assembly::State& st) {
    p_before = p;
    Correction again = corrector.correct(st, p, plane, max_iterations);
    PassSolve out;
    out.converged = again.ok;
    out.start_relative = again.start_relative;
    out.result = as_newton_result(again);
    if (!again.ok) {
      out.result.status = again.status;
      out.result.message = fmt("at p = %.8g: ", p_before) + again.message;
    }
    return out;
  };
  passes.restore = [&](assembly::State& st) {
    p = p_before;
    corrector.at(p, st);
  };
  return relax.relax(s, passes);
}

}  // namespace

ArcLengthContinuation::ArcLengthContinuation(NewtonSolver& newton, ArcLengthOptions options,
                                             SetParameter set_parameter, ArcRelaxation relax,
                                             Log log)
    : newton_(newton),
      o_(std::move(options)),
      set_(std::move(set_parameter)),
      relax_(std::move(relax)),
      log_(std::move(log)) {
  const double span = o_.end - o_.start;
  const double h = o_.parameter_step > 0.0
                       ? o_.parameter_step
                       : 1e-6 * std::max({std::abs(o_.start), std::abs(o_.end), std::abs(span), 1e-300});
  corrector_ = std::make_unique<ArcLengthCorrector>(newton_, set_, h);
  p_k_ = o_.start;
}

ArcLengthContinuation::~ArcLengthContinuation() = default;

bool ArcLengthContinuation::start(assembly::State& state, ArcLengthPoint& point) {
  const assembly::Assembler& a = newton_.assembler();
  const int m = a.constraint_count();
  const double dir = o_.end >= o_.start ? 1.0 : -1.0;
  // The start: an equilibrium at p = start (NewtonSolver, with its inertia control).
  assembly::State trial = state;
  if (set_) set_(o_.start, trial);
  NewtonResult nr = newton_.solve(trial);
  if (!nr.converged()) {
    message_ = "no equilibrium at the start parameter " + fmt("%g", o_.start) + ": " + nr.message;
    log_.warning("arc length: " + message_);
    return false;
  }
  state = trial;
  point = ArcLengthPoint{};
  point.parameter = o_.start;
  point.tangent_parameter = dir;
  point.newton = std::move(nr);
  // The start's relaxation passes, at fixed p = start (header comment: without them the
  // first re-reference would leave the start off the path).
  {
    Hyperplane at_start;
    at_start.fixed_p = true;
    at_start.p0 = o_.start;
    double p = o_.start;
    const RelaxedPoint passes =
        relax_point(*corrector_, relax_, newton_.options().max_iterations, at_start, state, p);
    point.passes = passes.passes;
    point.relaxed = passes.relaxed;
    point.relax_note = passes.note;
    if (passes.last) {
      const int iterations = point.newton.iterations + passes.iterations;
      point.newton = *passes.last;
      point.newton.iterations = iterations;
    }
  }

  // Start tangent: J b = -F_p, t ~ dir (b, 1) (header comment).
  p_k_ = o_.start;
  u_k_ = a.gather_free(state.x);
  tu_ = Eigen::VectorXd::Zero(u_k_.size());
  tl_ = Eigen::VectorXd::Zero(m);
  tp_ = dir;
  theta_ = o_.scale;
  corrector_->at(p_k_, state);
  if (corrector_->assemble(state)) {
    const Eigen::VectorXd fp = corrector_->dF_dp(state, p_k_);
    const KktColumns sol = corrector_->solve(fp);
    if (sol.ok && sol.dx.allFinite() && sol.dlambda.allFinite()) {
      tu_ = dir * sol.dx.col(0);
      if (m > 0) tl_ = dir * sol.dlambda.col(0);
      if (theta_ <= 0.0) theta_ = tu_.norm() > 0.0 ? tu_.norm() : 1.0;
    } else {
      log_.warning("arc length: tangent solve at the start failed (" + sol.failure +
                   "); the first predictor moves p only");
    }
  }
  if (theta_ <= 0.0) theta_ = 1.0;
  const double len = std::sqrt(tu_.squaredNorm() / (theta_ * theta_) + tp_ * tp_);
  tu_ /= len;
  tl_ /= len;
  tp_ /= len;
  const double max_step = o_.max_step > 0.0 ? o_.max_step : std::abs(o_.end - o_.start);
  ds_ = std::min(std::abs(o_.initial_step), max_step);
  log_.info(fmt("arc length: theta = %.6g nm per parameter unit, start tangent dp/ds = %.4g", theta_, tp_));
  return true;
}

bool ArcLengthContinuation::next(assembly::State& state, ArcLengthPoint& point) {
  const assembly::Assembler& a = newton_.assembler();
  const int m = a.constraint_count();
  const double dir = o_.end >= o_.start ? 1.0 : -1.0;
  const double max_step = o_.max_step > 0.0 ? o_.max_step : std::abs(o_.end - o_.start);
  const int max_iterations = newton_.options().max_iterations;
  const double theta2 = theta_ * theta_;
  if (done()) return false;
  int cutbacks = 0;
  std::string last_failure;
  // Set when a corrector lands beyond p = end although its predictor did not: the step is
  // then redone as the end step. Without it the path went past `end` and the end step came
  // back to it, a turn of dp/ds reported as a (false) limit point (the budding fold runs).
  bool overshot = false;
  while (true) {
    // Predictor and hyperplane (or the end point at exactly p = end).
    Hyperplane plane;
    plane.u0 = u_k_;
    plane.tu = tu_;
    plane.tp = tp_;
    plane.ds = ds_;
    plane.theta2 = theta2;
    plane.p0 = p_k_;
    double sigma = ds_;  // distance along the tangent of the predictor
    const bool end_step =
        dir * tp_ > 0.0 && (overshot || dir * (p_k_ + ds_ * tp_ - o_.end) >= 0.0);
    if (end_step) {
      plane.fixed_p = true;
      plane.p0 = o_.end;
      sigma = (o_.end - p_k_) / tp_;
    }
    assembly::State trial = state;
    a.add_to_free(tu_, sigma, trial.x);
    if (m > 0) trial.multipliers = state.multipliers + sigma * tl_;
    double p = end_step ? o_.end : p_k_ + sigma * tp_;
    Correction corr = corrector_->correct(trial, p, plane, max_iterations);
    if (!corr.ok) {
      ++failed_attempts_;
      ++cutbacks;
      last_failure = std::string(to_string(corr.status)) + " (" + corr.message + ")";
      log_.warning(fmt("arc length: step ds = %.4g from p = %.8g failed: ", ds_, p_k_) + last_failure +
                   fmt("; cutting back to ds = %.4g", ds_ * o_.cutback));
      ds_ *= o_.cutback;
      if (ds_ < o_.min_step) {
        message_ = fmt("arc-length step %.3g below the minimum %.3g at p = %.8g", ds_, o_.min_step, p_k_) +
                   "; last corrector failure: " + last_failure;
        log_.warning("arc length: " + message_);
        corrector_->at(p_k_, state);  // the problem back at the last converged point
        return false;
      }
      continue;
    }
    if (!end_step && !overshot && dir * tp_ > 0.0 && dir * (p - o_.end) > 0.0) {
      overshot = true;
      log_.info(fmt("arc length: the corrector passed p = end (%.8g); solving the end point", p));
      continue;
    }
    const int corrector_iterations = corr.iterations;  // the step's own difficulty
    // The corrected point before the passes: on the path of the problem that the last point
    // is an equilibrium of (ArcRelaxation::secant_before_passes).
    const Eigen::VectorXd u_corrected = a.gather_free(trial.x);
    const double p_corrected = p;
    const Eigen::VectorXd l_corrected = trial.multipliers;
    // Relaxation passes on the same hyperplane (header comment).
    const RelaxedPoint relaxation =
        relax_point(*corrector_, relax_, max_iterations, plane, trial, p);
    const int iterations = corr.iterations + relaxation.iterations;
    // Secant tangent through the last two points (the direction of the step taken), or to
    // the point before the passes.
    const Eigen::VectorXd u = a.gather_free(trial.x);
    const double len = std::sqrt((u - u_k_).squaredNorm() / theta2 + (p - p_k_) * (p - p_k_));
    const bool before = relax_.secant_before_passes && relaxation.passes > 0;
    const Eigen::VectorXd du = (before ? u_corrected : u) - u_k_;
    const double dpk = (before ? p_corrected : p) - p_k_;
    const double len_secant = before ? std::sqrt(du.squaredNorm() / theta2 + dpk * dpk) : len;
    const double tp_new = len_secant > 0.0 ? dpk / len_secant : tp_;
    if (tp_new * tp_ < 0.0) {
      ++limit_points_;
      log_.info(fmt("arc length: limit point passed between p = %.8g and p = %.8g (dp/ds %+.3g -> %+.3g)",
                    p_k_, p, tp_, tp_new));
    }
    if (len_secant > 0.0) {
      tu_ = du / len_secant;
      if (m > 0) tl_ = ((before ? l_corrected : trial.multipliers) - state.multipliers) / len_secant;
      tp_ = tp_new;
    }
    s_total_ += len;
    state = std::move(trial);
    u_k_ = u;
    p_k_ = p;
    ++count_;
    point = ArcLengthPoint{};
    point.parameter = p;
    point.arc_length = s_total_;
    point.step = end_step ? len : ds_;
    point.tangent_parameter = tp_;
    point.newton = relaxation.last ? *relaxation.last : as_newton_result(corr);
    point.newton.iterations = iterations;
    point.cutbacks = cutbacks;
    point.passes = relaxation.passes;
    point.relaxed = relaxation.relaxed;
    point.relax_note = relaxation.note;
    point.at_end = end_step;
    log_.info(fmt("arc length: point %.0f  p = %.8g  s = %.6g  ds = %.4g", count_, p, s_total_, ds_) +
              fmt("  dp/ds %+.3f  %.0f iterations", tp_, iterations));
    if (end_step) {
      finished_ = true;
      message_ = "reached p = " + fmt("%g", p) + " in " + std::to_string(count_) +
                 " arc-length steps (" + std::to_string(limit_points_) + " limit points)";
    } else {
      if (corrector_iterations <= o_.easy_iterations) ds_ = std::min(ds_ * o_.growth, max_step);
      if (count_ >= o_.max_steps)
        message_ = "stopped after max_steps = " + std::to_string(o_.max_steps) +
                   fmt(" arc-length steps at p = %.8g (end %g not reached; %.0f limit points)", p_k_,
                       o_.end, limit_points_);
    }
    return true;
  }
}

void ArcLengthContinuation::switch_branch(const assembly::State& state, double parameter,
                                          const Eigen::VectorXd& mode,
                                          const Eigen::VectorXd& mode_multipliers, double step) {
  const assembly::Assembler& a = newton_.assembler();
  const int m = a.constraint_count();
  const double norm = mode.norm();
  if (!(norm > 0.0) || mode.size() != a.free_dof_count())
    throw std::invalid_argument("ArcLengthContinuation::switch_branch: the mode must be a "
                                "non-zero free-dof vector");
  u_k_ = a.gather_free(state.x);
  p_k_ = parameter;
  // Unit tangent in the path metric |du|^2 / theta^2 + dp^2 (header comment): all of it
  // along the mode, none along p.
  tu_ = (theta_ / norm) * mode;
  tl_ = m > 0 && mode_multipliers.size() == m ? Eigen::VectorXd((theta_ / norm) * mode_multipliers)
                                               : Eigen::VectorXd::Zero(m);
  tp_ = 0.0;
  const double max_step = o_.max_step > 0.0 ? o_.max_step : std::abs(o_.end - o_.start);
  ds_ = std::min(std::abs(step), max_step);
  log_.info(fmt("arc length: branch switch at p = %.8g along the critical mode, first step ds = %.4g",
                p_k_, ds_));
}

ArcLengthResult continue_arc_length(NewtonSolver& newton, assembly::State& state,
                                    const ArcLengthOptions& o, const SetParameter& set_parameter,
                                    const OnArcPoint& on_point, const ArcRelaxation& relax,
                                    const Log& log) {
  ArcLengthResult result;
  result.parameter = o.start;
  ArcLengthContinuation arc(newton, o, set_parameter, relax, log);
  ArcLengthPoint point;
  bool ok = arc.start(state, point);
  while (ok) {
    result.total_iterations += point.newton.iterations;
    result.parameter = point.parameter;
    if (on_point) on_point(point, state);
    result.points.push_back(std::move(point));
    if (arc.done()) break;
    ok = arc.next(state, point);
  }
  result.completed = arc.finished();
  result.message = arc.message();
  result.limit_points = arc.limit_points();
  result.failed_attempts = arc.failed_attempts();
  result.scale = arc.scale();
  return result;
}

}  // namespace memshell::solver
