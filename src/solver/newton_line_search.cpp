// The globalisation of NewtonSolver (newton.h "Globalisation"): the merit function along
// one Newton step, the backtracking line search on it and the Levenberg-Marquardt trust
// region. solve_pass (newton.cpp) computes the step; these judge it.
#include <cmath>
#include <cstdio>
#include <limits>

#include "memshell/solver/newton.h"

namespace memshell::solver {

namespace {

/// A number in messages: %.3g keeps small residuals visible (std::to_string prints 0.000000).
std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

bool finite_gradient(const assembly::SystemValues& v) {
  if (!std::isfinite(v.energy.total) || !v.constraint_values.allFinite()) return false;
  return v.gradient.allFinite() && v.constraint_gradients.allFinite();
}

}  // namespace

/// The merit function along one Newton step (dx, dlambda, deta) from `current`, scaled by
/// `scale` (the max_step_norm cap): the energy, the augmented Lagrangian, or none (root
/// finding: the residual norm).
struct NewtonSolver::Merit {
  NewtonSolver& solver;
  const Residual& r;
  const KktSolution& step;
  const Eigen::VectorXd& deta;
  const assembly::State& current;
  double scale = 1.0;
  double penalty = 0.0;
  bool energy_merit = false, lagrangian_merit = false, descent = false;
  double f0 = 0.0, d0 = 0.0;  // the merit and its slope at alpha = 0

  Merit(NewtonSolver& s, const Residual& r_, const KktSolution& step_, const Eigen::VectorXd& deta_,
        const assembly::State& current_, double scale_, double& rho)
      : solver(s), r(r_), step(step_), deta(deta_), current(current_), scale(scale_) {
    const int m = solver.assembler_.constraint_count();
    const auto* gauge = solver.gauge_;
    const double e0 = solver.values_.energy.total;
    const double slope = solver.values_.gradient.dot(step.dx) * scale;  // dE/dalpha at 0
    const bool constrained = m > 0 || gauge;
    energy_merit = !constrained && slope < 0.0;
    // With constraints: the augmented Lagrangian phi = E + lambda^T c + rho/2 |c|^2,
    // c = G - G0, along (dx, dlambda). Its slope at alpha = 0 is
    //     D = r_x^T dx + c^T dlambda + rho (C c)^T dx = a - rho |c|^2   (C^T dx = -c),
    // so rho >= 2a / |c|^2 makes the step a descent direction (Nocedal & Wright 2006,
    // sec. 18.3 and 17.3); rho never decreases within a solve.
    // The gauge rows are constraints like the others: eta^T c + rho/2 |c|^2 in phi.
    lagrangian_merit = constrained && solver.options_.linear.inertia_control;
    double phi0 = 0.0, phi_slope = 0.0;
    if (lagrangian_merit) {
      double a = (r.r_x.dot(step.dx) + r.r_c.dot(step.dlambda)) * scale;
      double cc = r.r_c.squaredNorm();
      if (gauge) {
        a += r.r_g.dot(deta) * scale;
        cc += r.r_g.squaredNorm();
      }
      if (a > 0.0 && cc > 0.0) rho = std::max(rho, 2.0 * a / (cc * scale));
      phi0 = e0 + current.multipliers.dot(r.r_c) + 0.5 * rho * cc;
      if (gauge) phi0 += current.gauge.dot(r.r_g);
      phi_slope = a - rho * cc * scale;
    }
    penalty = rho;
    // The merit is used only where the step descends it (energy or augmented Lagrangian).
    descent = energy_merit || (lagrangian_merit && phi_slope < 0.0);
    f0 = energy_merit ? e0 : phi0;
    d0 = energy_merit ? slope : phi_slope;
  }

  /// trial = current + alpha (dx, dlambda, deta).
  void place(assembly::State& trial, double alpha) const {
    trial.x = current.x;
    solver.assembler_.add_to_free(step.dx, alpha, trial.x);
    trial.multipliers = current.multipliers + alpha * step.dlambda;
    if (solver.gauge_) trial.gauge = current.gauge + alpha * deta;
  }

  /// The augmented Lagrangian at s from its assembled values v (and gauge_trial_).
  double lagrangian(const assembly::State& s, const assembly::SystemValues& v) const {
    const int m = solver.assembler_.constraint_count();
    double phi = v.energy.total;
    for (int k = 0; k < m; ++k) {
      const double ck = v.constraint_values[k] - solver.assembler_.constraint_target(k);
      phi += s.multipliers[k] * ck + 0.5 * penalty * ck * ck;
    }
    if (solver.gauge_)
      phi +=
          s.gauge.dot(solver.gauge_trial_.c) + 0.5 * penalty * solver.gauge_trial_.c.squaredNorm();
    return phi;
  }

  /// The merit at a trial state (energy-only assembly into trial_); NaN where it is not
  /// finite.
  double at(const assembly::State& t) {
    solver.assemble_at(t, assembly::AssemblyRequest{false, false}, false, solver.trial_,
                       solver.gauge_trial_);
    const double f = energy_merit ? solver.trial_.energy.total : lagrangian(t, solver.trial_);
    return std::isfinite(f) && solver.trial_.constraint_values.allFinite()
               ? f
               : std::numeric_limits<double>::quiet_NaN();
  }

  /// The residual norm at a trial state (gradient assembly into trial_), NaN where the
  /// assembled values are not finite.
  double residual_at(const assembly::State& t) {
    solver.assemble_at(t, assembly::AssemblyRequest{true, false}, true, solver.trial_,
                       solver.gauge_trial_);
    if (!finite_gradient(solver.trial_)) return std::numeric_limits<double>::quiet_NaN();
    return solver.residual(t, solver.trial_, &solver.gauge_trial_).norm;
  }

  /// Near convergence the predicted decrease is below the merit's own rounding (which for
  /// a term like sqrt(1 + d^2) - 1 is absolute, not relative to E): then a trial is judged
  /// by the residual norm instead.
  bool residual_decreases(const assembly::State& t, double alpha) {
    const double rn = residual_at(t);
    return !std::isnan(rn) && rn <= (1.0 - solver.options_.armijo * alpha / scale) * r.norm;
  }
};

NewtonSolver::StepOutcome NewtonSolver::judge_step(const Residual& r, const KktSolution& step,
                                                   const Eigen::VectorXd& deta, double scale,
                                                   double ref, int it,
                                                   const assembly::State& current,
                                                   Globalisation& g) {
  Merit merit(*this, r, step, deta, current, scale, g.penalty);
  return options_.trust_region ? trust_region_step(merit, ref, it, g)
                               : backtracking_step(merit, it);
}

NewtonSolver::StepOutcome NewtonSolver::trust_region_step(Merit& merit, double ref, int it,
                                                          Globalisation& g) {
  // Levenberg-Marquardt trust region (Nocedal & Wright 2006, sec. 4.3; More 1978): the
  // step d of (K + tau I) d = -r is the minimiser of the quadratic model in a ball whose
  // radius shrinks as tau grows. Its predicted decrease of the merit is
  //     pred = -D - 1/2 d^T K d = 1/2 (-D + tau |d|^2),
  // D the merit's slope along d (for the energy D = g^T d; with constraints the same
  // holds for the augmented Lagrangian, using C^T d = -c), since d^T K d = -D - tau |d|^2
  // on the Newton system. rho = actual / predicted decrease: accept if rho > 1e-4,
  // widen the region (tau / 4) if rho > 3/4, shrink it (tau x 4) if rho < 1/4.
  const NewtonOptions& o = options_;
  const double scale = merit.scale;
  const Residual& r = merit.r;
  StepOutcome out;
  out.trial = merit.current;
  out.alpha = scale;
  ++out.trials;
  merit.place(out.trial, scale);
  double rho = -1.0;
  if (merit.descent) {
    const double f = merit.at(out.trial);
    if (std::isfinite(f)) {
      const double pred =
          0.5 * (-merit.d0 + merit.step.shift * scale * scale * merit.step.dx.squaredNorm());
      if (pred <= o.energy_resolution * (1.0 + std::abs(merit.f0)))
        rho = merit.residual_decreases(out.trial, scale) ? 1.0 : -1.0;  // E cannot judge
      else
        rho = (merit.f0 - f) / pred;
    }
  } else {  // root finding (no inertia control): the residual must fall
    const double rn = merit.residual_at(out.trial);
    if (!std::isnan(rn)) rho = rn < r.norm ? 1.0 : -1.0;
  }
  // Shrink: tau from 1e-3 max |K_ii| (Marquardt's start), then by nu = 4, 8, 16, ...
  // over consecutive poor steps (Nielsen 1999). Widen: tau / 4, and never above the
  // relative residual, so that tau_k = O(|F_k|) and the end is quadratic again
  // (Yamashita & Fukushima 2001); below 1e-12 it is the Newton step.
  if (rho < 0.25) {
    g.tr_shift = std::max(g.tr_nu * g.tr_shift, 1e-3);
    g.tr_nu *= 2.0;
  } else {
    g.tr_nu = 4.0;
    if (rho > 0.75) g.tr_shift = std::min(g.tr_shift / 4.0, r.norm / ref);
    if (g.tr_shift < 1e-12) g.tr_shift = 0.0;
  }
  if (rho <= 1e-4) {
    if (g.tr_shift > o.trust_region_max_shift) {
      out.kind = StepOutcome::Kind::failed;
      out.status = NewtonStatus::line_search_failed;
      out.message = "trust region collapsed at iteration " + std::to_string(it) + " (shift " +
                    sci(merit.step.shift) + " pN/nm, no decrease of the merit function)";
      return out;
    }
    out.kind = StepOutcome::Kind::rejected;
    return out;
  }
  out.kind = StepOutcome::Kind::accepted;
  return out;
}

NewtonSolver::StepOutcome NewtonSolver::backtracking_step(Merit& merit, int it) {
  const NewtonOptions& o = options_;
  const double scale = merit.scale;
  const Residual& r = merit.r;
  StepOutcome out;
  out.trial = merit.current;
  double alpha = scale;
  bool accepted = false, any_finite = false;
  while (true) {
    o.stop.throw_if_stopped();
    ++out.trials;
    merit.place(out.trial, alpha);
    if (!o.line_search) {
      accepted = out.trial.x.allFinite();
      break;
    }
    if (merit.descent) {
      const double f = merit.at(out.trial);
      if (std::isfinite(f)) {
        any_finite = true;
        const double noise = 10.0 * std::numeric_limits<double>::epsilon() * std::abs(merit.f0);
        if (f <= merit.f0 + o.armijo * (alpha / scale) * merit.d0 + noise) {
          accepted = true;
          break;
        }
        if (std::abs((alpha / scale) * merit.d0) <=
                o.energy_resolution * (1.0 + std::abs(merit.f0)) &&
            merit.residual_decreases(out.trial, alpha)) {
          accepted = true;
          break;
        }
      }
    } else {
      const double rn = merit.residual_at(out.trial);
      if (!std::isnan(rn)) {
        any_finite = true;
        if (rn <= (1.0 - o.armijo * alpha / scale) * r.norm) {
          accepted = true;
          break;
        }
      }
    }
    alpha *= o.backtrack;
    if (alpha < o.min_step_length * scale) break;
  }
  out.alpha = alpha;
  if (accepted) {
    out.kind = StepOutcome::Kind::accepted;
    return out;
  }
  out.kind = StepOutcome::Kind::failed;
  if (o.line_search && !any_finite) {
    out.status = NewtonStatus::nan_detected;
    out.message = "every line-search trial was non-finite at iteration " + std::to_string(it);
    return out;
  }
  char buf[160];
  std::snprintf(
      buf, sizeof buf, "%s at iteration %d (alpha down to %.3g)",
      o.line_search ? "no sufficient decrease of the merit function" : "non-finite full step", it,
      alpha);
  out.status = o.line_search ? NewtonStatus::line_search_failed : NewtonStatus::nan_detected;
  out.message = buf;
  return out;
}

}  // namespace memshell::solver
