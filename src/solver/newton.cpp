#include "memshell/solver/newton.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "memshell/core/error.h"
#include "memshell/solver/grouped_order.h"

namespace memshell::solver {

const char* to_string(NewtonStatus s) {
  switch (s) {
    case NewtonStatus::converged: return "converged";
    case NewtonStatus::max_iterations: return "max_iterations";
    case NewtonStatus::diverged: return "diverged";
    case NewtonStatus::singular: return "singular";
    case NewtonStatus::nan_detected: return "nan_detected";
    case NewtonStatus::line_search_failed: return "line_search_failed";
  }
  return "unknown";
}

namespace {

/// A number in messages: %.3g keeps small residuals visible (std::to_string prints 0.000000).
std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

bool finite_values(const assembly::SystemValues& v, bool with_hessian) {
  if (!std::isfinite(v.energy.total) || !v.constraint_values.allFinite()) return false;
  if (!v.gradient.allFinite() || !v.constraint_gradients.allFinite()) return false;
  return !with_hessian || v.hessian.allFinite();
}

std::string format_iteration(const NewtonIteration& it) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "newton %3d  |F| %.3e  rel %.3e  E %.12e  alpha %.3g  |du| %.3e  shift %.2e  "
                "linear %.4f s  factorisations %d",
                it.iteration, it.residual, it.relative_residual, it.energy, it.step_length,
                it.step_norm, it.shift, it.linear_seconds, it.factorizations);
  return buf;
}

}  // namespace

NewtonSolver::NewtonSolver(const assembly::Assembler& assembler, NewtonOptions options, Log log)
    : assembler_(assembler),
      options_(std::move(options)),
      log_(std::move(log)),
      kkt_(assembler.pattern(), 0, {}, options_.backend),
      values_(assembler.make_values()),
      trial_(assembler.make_values()) {}

NewtonSolver::Residual NewtonSolver::residual(const assembly::State& s,
                                              const assembly::SystemValues& v,
                                              const GaugeValues* g) const {
  Residual r;
  const int m = assembler_.constraint_count();
  r.r_x = v.gradient;
  r.r_c.resize(m);
  for (int k = 0; k < m; ++k) {
    r.r_x += s.multipliers[k] * v.constraint_gradients.col(k);
    r.r_c[k] = v.constraint_values[k] - assembler_.constraint_target(k);
  }
  if (gauge_ && g) {
    gauge_->add_transpose_product(g->jacobian, s.gauge, r.r_x);
    r.r_g = g->c;
  }
  r.full_norm = std::sqrt(r.r_x.squaredNorm() + r.r_c.squaredNorm() + r.r_g.squaredNorm());
  r.norm = r.full_norm;
  if (subspace_.basis) {
    subspace_.basis->reduce(r.r_x, r.r_s);
    r.norm = std::sqrt(r.r_s.squaredNorm() + r.r_c.squaredNorm());
  }
  return r;
}

namespace {
/// Mean |K_ii| over the diagonal entries of an upper-triangular CSC matrix (pN/nm).
double mean_abs_diagonal(const assembly::SparsePattern& p, const Eigen::VectorXd& v) {
  double sum = 0.0;
  int count = 0;
  for (int j = 0; j < p.size; ++j) {
    const int end = p.column_starts[j + 1];
    if (end > p.column_starts[j] && p.row_indices[end - 1] == j) {
      sum += std::abs(v[end - 1]);
      ++count;
    }
  }
  return count > 0 ? sum / count : 0.0;
}
}  // namespace

void NewtonSolver::assemble_at(const assembly::State& s, const assembly::AssemblyRequest& request,
                               bool gauge_jacobian, assembly::SystemValues& v, GaugeValues& g) {
  assembler_.assemble(s, request, v);
  if (!gauge_) return;
  if (gauge_scale_ == 0.0 && options_.gauge_scale > 0.0) gauge_scale_ = options_.gauge_scale;
  if (gauge_scale_ == 0.0 && request.hessian) {
    // The rows' scale only conditions the system (mesh_gauge.h): that of the Hessian's
    // diagonal, so the bordered matrix is balanced; fixed once, so that every solve of a
    // run poses the same rows.
    gauge_scale_ = mean_abs_diagonal(assembler_.pattern(), v.hessian);
    if (!(gauge_scale_ > 0.0) || !std::isfinite(gauge_scale_)) gauge_scale_ = 1.0;
  }
  const double kappa = gauge_scale_ > 0.0 ? gauge_scale_ : 1.0;
  gauge_->evaluate(s.x, kappa, g.c, gauge_jacobian ? &g.jacobian : nullptr, &s.gauge,
                   request.hessian ? &v.hessian : nullptr);
}

void NewtonSolver::bordered_system(Eigen::MatrixXd& c_ext) {
  gauge_->extended_values(values_.hessian, gauge_values_.jacobian, bordered_values_);
  const int n = assembler_.free_dof_count();
  c_ext = Eigen::MatrixXd::Zero(n + gauge_->rows(), assembler_.constraint_count());
  c_ext.topRows(n) = values_.constraint_gradients;
}

KktSolution NewtonSolver::newton_step(const Residual& r, const KktOptions& linear,
                                      Eigen::VectorXd& deta) {
  if (subspace_.basis) {
    reduce_system();
    KktSolution step =
        reduced_kkt_->solve(reduced_hessian_, reduced_constraints_, r.r_s, r.r_c, linear);
    if (step.ok) {
      const Eigen::VectorXd ds = std::move(step.dx);
      subspace_.basis->expand(ds, step.dx);
    }
    return step;
  }
  if (!gauge_) return kkt_.solve(values_.hessian, values_.constraint_gradients, r.r_x, r.r_c, linear);
  Eigen::MatrixXd c_ext;
  bordered_system(c_ext);
  Eigen::VectorXd r_ext(r.r_x.size() + r.r_g.size());
  r_ext << r.r_x, r.r_g;
  KktSolution step = bordered_kkt_->solve(bordered_values_, c_ext, r_ext, r.r_c, linear);
  if (step.ok) {
    deta = step.dx.tail(r.r_g.size());
    const Eigen::VectorXd dx = step.dx.head(r.r_x.size());
    step.dx = dx;
  }
  return step;
}

ConstrainedInertia NewtonSolver::converged_inertia() {
  if (subspace_.basis) {
    // The stability of the reduced problem: the tangential directions are not modes of the
    // shape (docs/solver.md "Normal-only updates on closed surfaces").
    reduce_system();
    return reduced_kkt_->constrained_inertia(reduced_hessian_, reduced_constraints_);
  }
  if (!gauge_) return kkt_.constrained_inertia(values_.hessian, values_.constraint_gradients);
  Eigen::MatrixXd c_ext;
  bordered_system(c_ext);
  return bordered_kkt_->constrained_inertia(bordered_values_, c_ext);
}

void NewtonSolver::set_gauge(assembly::MeshGauge* gauge) {
  MEMSHELL_ASSERT(!gauge || !subspace_.basis, "the mesh gauge does not combine with a subspace");
  gauge_ = gauge;
  gauge_scale_ = 0.0;
  bordered_kkt_.reset();
  if (gauge_)
    bordered_kkt_ = std::make_unique<KktSolver>(
        gauge_->extended_pattern(), gauge_->rows(),
        grouped_amd_order(gauge_->extended_pattern(), gauge_->extended_groups()));
}

void NewtonSolver::reduce_system() {
  subspace_.basis->reduce_hessian(values_.hessian, reduced_hessian_);
  subspace_.basis->reduce(values_.constraint_gradients, reduced_constraints_);
}

void NewtonSolver::set_subspace(SubspaceUpdate update) {
  subspace_ = std::move(update);
  reduced_kkt_.reset();
  if (subspace_.basis) {
    MEMSHELL_ASSERT(subspace_.basis->full_size() == assembler_.free_dof_count(),
                    "the subspace basis belongs to another assembler");
    reduced_kkt_ = std::make_unique<KktSolver>(subspace_.basis->pattern());
  }
}

NewtonResult NewtonSolver::solve(assembly::State& state) {
  if (!subspace_.basis) return solve_pass(state);
  const assembly::State start = state;
  std::vector<NewtonIteration> history;
  int iterations = 0;
  for (int pass = 1;; ++pass) {
    assembly::State at = state;
    assembler_.apply_fixed(at.x);
    subspace_.refresh(at, *subspace_.basis);
    NewtonResult r = solve_pass(state);
    const double start_residual = r.history.empty() ? 0.0 : r.history.front().relative_residual;
    iterations += r.iterations;
    history.insert(history.end(), r.history.begin(), r.history.end());
    r.iterations = iterations;
    r.history = history;
    r.passes = pass;
    if (!r.converged()) {
      r.message = "normal pass " + std::to_string(pass) + ": " + r.message;
      state = start;
      return r;
    }
    // Done when this pass started in equilibrium to sqrt(tolerance) (header comment): the
    // normals of the next pass would differ from this one's by O(that residual), and the
    // energy, stationary, by its square.
    const bool done = r.history.back().iteration == 0 ||
                      start_residual <= std::sqrt(options_.tolerance);
    if (done || pass == subspace_.max_passes) {
      if (!done) {
        r.message += "; the normal passes were still moving after " + std::to_string(pass) +
                     " passes (start residual " + sci(start_residual) + ")";
        log_.warning("newton: " + r.message);
      } else {
        r.message = "converged in " + std::to_string(iterations) + " iterations over " +
                    std::to_string(pass) + " normal passes";
      }
      return r;
    }
  }
}

double NewtonSolver::residual_norm(const assembly::State& s) {
  assembly::State t = s;
  assembler_.apply_fixed(t.x);
  if (t.multipliers.size() != assembler_.constraint_count())
    t.multipliers = Eigen::VectorXd::Zero(assembler_.constraint_count());
  if (gauge_ && t.gauge.size() != gauge_->rows()) t.gauge = Eigen::VectorXd::Zero(gauge_->rows());
  assemble_at(t, assembly::AssemblyRequest{true, false}, true, trial_, gauge_trial_);
  return residual(t, trial_, &gauge_trial_).full_norm;
}

NewtonResult NewtonSolver::solve_pass(assembly::State& state) {
  const NewtonOptions& o = options_;
  const int m = assembler_.constraint_count();
  NewtonResult result;
  const assembly::State start = state;
  assembly::State current = state;
  assembler_.apply_fixed(current.x);
  if (current.multipliers.size() != m) current.multipliers = Eigen::VectorXd::Zero(m);
  // The gauge's frames follow the start of every solve (its multipliers carried over).
  if (gauge_) gauge_->set_frames(current.x, current.gauge);
  GaugeValues* const gv = gauge_ ? &gauge_values_ : nullptr;

  auto fail = [&](NewtonStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.last_iterate = current;
    state = start;
    log_.warning("newton: " + std::string(to_string(status)) + ": " + result.message);
    return result;
  };

  const assembly::AssemblyRequest full{true, true};
  assemble_at(current, full, true, values_, gauge_values_);
  if (!current.x.allFinite() || !current.multipliers.allFinite() ||
      !finite_values(values_, true)) {
    result.energy = values_.energy;
    return fail(NewtonStatus::nan_detected, "non-finite state, energy, gradient or Hessian at the start");
  }
  Residual r = residual(current, values_, gv);
  const double ref = std::max({r.norm, o.residual_scale, values_.force_scale,
                               std::numeric_limits<double>::min()});
  result.reference_residual = ref;

  NewtonIteration row;
  double penalty = 0.0;  // rho of the augmented-Lagrangian merit (constraints only)
  // Trust region (options.trust_region): the regularisation of K, relative to max |K_ii|
  // (KktOptions::minimum_shift); 0 = the Newton step. A rejected step leaves the state as it
  // is and the next iteration solves with a larger shift.
  double tr_shift = 0.0, tr_nu = 4.0;
  bool rejected = false;
  for (int it = 0;; ++it) {
    row.iteration = it;
    row.residual = r.norm;
    row.relative_residual = r.norm / ref;
    row.energy = values_.energy.total;
    result.history.push_back(row);
    log_.info(format_iteration(row));
    if (observer_) observer_(row);
    result.iterations = it;
    result.residual = r.norm;
    result.relative_residual = r.norm / ref;
    result.energy = values_.energy;
    result.constraint_values = values_.constraint_values;

    const bool small_step =
        it > 0 && !rejected &&
        row.step_norm <= o.step_tolerance * std::max(1.0, current.x.lpNorm<Eigen::Infinity>());
    if (r.norm <= o.tolerance * ref || r.norm <= o.absolute_tolerance ||
        (small_step && r.norm <= std::sqrt(o.tolerance) * ref)) {
      result.status = NewtonStatus::converged;
      result.message = "converged in " + std::to_string(it) + " iterations";
      if (o.compute_inertia) result.inertia = converged_inertia();
      result.full_residual = r.full_norm;
      result.last_iterate = current;
      state = current;
      return result;
    }
    if (r.norm > o.divergence_factor * ref)
      return fail(NewtonStatus::diverged, "residual " + sci(r.norm) + " exceeds " +
                                              sci(o.divergence_factor) + " x reference " +
                                              sci(ref));
    if (it >= o.max_iterations)
      return fail(NewtonStatus::max_iterations,
                  "no convergence in " + std::to_string(o.max_iterations) +
                      " iterations (relative residual " + sci(r.norm / ref) + ")");

    o.stop.throw_if_stopped();  // (state is untouched until convergence)

    // Newton step (in the subspace: solve for ds, then du = N ds).
    Eigen::VectorXd deta;  // the gauge multipliers' step
    KktOptions linear = o.linear;
    if (o.trust_region) linear.minimum_shift = tr_shift;
    KktSolution step = newton_step(r, linear, deta);
    if (!step.ok)
      return fail(NewtonStatus::singular, "linear system " + step.failure + " at iteration " +
                                              std::to_string(it));
    if (!step.dx.allFinite() || !step.dlambda.allFinite() || !deta.allFinite())
      return fail(NewtonStatus::nan_detected, "non-finite Newton step at iteration " + std::to_string(it));
    double scale = 1.0;
    const double dx_inf = step.dx.lpNorm<Eigen::Infinity>();
    if (o.max_step_norm > 0.0 && dx_inf > o.max_step_norm) scale = o.max_step_norm / dx_inf;

    // Line search on the merit function (header comment).
    const double e0 = values_.energy.total;
    const double slope = values_.gradient.dot(step.dx) * scale;  // dE/dalpha at alpha = 0
    const bool constrained = m > 0 || gauge_;
    const bool energy_merit = !constrained && slope < 0.0;
    // With constraints: the augmented Lagrangian phi = E + lambda^T c + rho/2 |c|^2,
    // c = G - G0, along (dx, dlambda). Its slope at alpha = 0 is
    //     D = r_x^T dx + c^T dlambda + rho (C c)^T dx = a - rho |c|^2   (C^T dx = -c),
    // so rho >= 2a / |c|^2 makes the step a descent direction (Nocedal & Wright 2006,
    // sec. 18.3 and 17.3); rho never decreases within a solve.
    // The gauge rows are constraints like the others: eta^T c + rho/2 |c|^2 in phi.
    const bool lagrangian_merit = constrained && o.linear.inertia_control;
    double phi0 = 0.0, phi_slope = 0.0;
    if (lagrangian_merit) {
      double a = (r.r_x.dot(step.dx) + r.r_c.dot(step.dlambda)) * scale;
      double cc = r.r_c.squaredNorm();
      if (gauge_) {
        a += r.r_g.dot(deta) * scale;
        cc += r.r_g.squaredNorm();
      }
      if (a > 0.0 && cc > 0.0) penalty = std::max(penalty, 2.0 * a / (cc * scale));
      phi0 = e0 + current.multipliers.dot(r.r_c) + 0.5 * penalty * cc;
      if (gauge_) phi0 += current.gauge.dot(r.r_g);
      phi_slope = a - penalty * cc * scale;
    }
    auto merit = [&](const assembly::State& s, const assembly::SystemValues& v) {
      double phi = v.energy.total;
      for (int k = 0; k < m; ++k) {
        const double ck = v.constraint_values[k] - assembler_.constraint_target(k);
        phi += s.multipliers[k] * ck + 0.5 * penalty * ck * ck;
      }
      if (gauge_) phi += s.gauge.dot(gauge_trial_.c) + 0.5 * penalty * gauge_trial_.c.squaredNorm();
      return phi;
    };
    double alpha = scale;
    int trials = 0;
    bool accepted = false, any_finite = false;
    assembly::State trial = current;
    // Near convergence the predicted decrease is below the merit's own rounding (which for
    // a term like sqrt(1 + d^2) - 1 is absolute, not relative to E): then a trial is judged
    // by the residual norm instead.
    auto residual_decreases = [&](const assembly::State& t) {
      assemble_at(t, assembly::AssemblyRequest{true, false}, true, trial_, gauge_trial_);
      return finite_values(trial_, false) &&
             residual(t, trial_, &gauge_trial_).norm <= (1.0 - o.armijo * alpha / scale) * r.norm;
    };
    // The merit at a trial state (energy-only assembly into trial_); NaN where it is not
    // finite. Used only where the step descends the merit (energy or augmented Lagrangian).
    const bool descent = energy_merit || (lagrangian_merit && phi_slope < 0.0);
    const double f0 = energy_merit ? e0 : phi0;
    const double d0 = energy_merit ? slope : phi_slope;
    auto merit_at = [&](const assembly::State& t) {
      assemble_at(t, assembly::AssemblyRequest{false, false}, false, trial_, gauge_trial_);
      const double f = energy_merit ? trial_.energy.total : merit(t, trial_);
      return std::isfinite(f) && trial_.constraint_values.allFinite()
                 ? f
                 : std::numeric_limits<double>::quiet_NaN();
    };
    rejected = false;
    if (o.trust_region) {
      // Levenberg-Marquardt trust region (Nocedal & Wright 2006, sec. 4.3; More 1978): the
      // step d of (K + tau I) d = -r is the minimiser of the quadratic model in a ball whose
      // radius shrinks as tau grows. Its predicted decrease of the merit is
      //     pred = -D - 1/2 d^T K d = 1/2 (-D + tau |d|^2),
      // D the merit's slope along d (for the energy D = g^T d; with constraints the same
      // holds for the augmented Lagrangian, using C^T d = -c), since d^T K d = -D - tau |d|^2
      // on the Newton system. rho = actual / predicted decrease: accept if rho > 1e-4,
      // widen the region (tau / 4) if rho > 3/4, shrink it (tau x 4) if rho < 1/4.
      ++trials;
      trial.x = current.x;
      assembler_.add_to_free(step.dx, scale, trial.x);
      trial.multipliers = current.multipliers + scale * step.dlambda;
      if (gauge_) trial.gauge = current.gauge + scale * deta;
      double rho = -1.0;
      if (descent) {
        const double f = merit_at(trial);
        if (std::isfinite(f)) {
          any_finite = true;
          const double pred = 0.5 * (-d0 + step.shift * scale * scale * step.dx.squaredNorm());
          if (pred <= o.energy_resolution * (1.0 + std::abs(f0)))
            rho = residual_decreases(trial) ? 1.0 : -1.0;  // E no longer resolves the step
          else
            rho = (f0 - f) / pred;
        }
      } else {  // root finding (no inertia control): the residual must fall
        assemble_at(trial, assembly::AssemblyRequest{true, false}, true, trial_, gauge_trial_);
        if (finite_values(trial_, false)) {
          any_finite = true;
          rho = residual(trial, trial_, &gauge_trial_).norm < r.norm ? 1.0 : -1.0;
        }
      }
      // Shrink: tau from 1e-3 max |K_ii| (Marquardt's start), then by nu = 4, 8, 16, ...
      // over consecutive poor steps (Nielsen 1999). Widen: tau / 4, and never above the
      // relative residual, so that tau_k = O(|F_k|) and the end is quadratic again
      // (Yamashita & Fukushima 2001); below 1e-12 it is the Newton step.
      if (rho < 0.25) {
        tr_shift = std::max(tr_nu * tr_shift, 1e-3);
        tr_nu *= 2.0;
      } else {
        tr_nu = 4.0;
        if (rho > 0.75) tr_shift = std::min(tr_shift / 4.0, r.norm / ref);
        if (tr_shift < 1e-12) tr_shift = 0.0;
      }
      if (rho <= 1e-4) {
        if (tr_shift > o.trust_region_max_shift)
          return fail(NewtonStatus::line_search_failed,
                      "trust region collapsed at iteration " + std::to_string(it) + " (shift " +
                          sci(step.shift) + " pN/nm, no decrease of the merit function)");
        rejected = true;
        row = NewtonIteration{};
        row.shift = step.shift;
        row.linear_seconds = step.seconds;
        row.factorizations = step.factorizations;
        row.line_search_trials = trials;
        continue;
      }
      accepted = true;
    }
    while (!o.trust_region) {
      o.stop.throw_if_stopped();
      ++trials;
      trial.x = current.x;
      assembler_.add_to_free(step.dx, alpha, trial.x);
      trial.multipliers = current.multipliers + alpha * step.dlambda;
      if (gauge_) trial.gauge = current.gauge + alpha * deta;
      if (!o.line_search) {
        accepted = trial.x.allFinite();
        break;
      }
      if (descent) {
        const double f = merit_at(trial);
        if (std::isfinite(f)) {
          any_finite = true;
          const double noise = 10.0 * std::numeric_limits<double>::epsilon() * std::abs(f0);
          if (f <= f0 + o.armijo * (alpha / scale) * d0 + noise) {
            accepted = true;
            break;
          }
          if (std::abs((alpha / scale) * d0) <= o.energy_resolution * (1.0 + std::abs(f0)) &&
              residual_decreases(trial)) {
            accepted = true;
            break;
          }
        }
      } else {
        assemble_at(trial, assembly::AssemblyRequest{true, false}, true, trial_, gauge_trial_);
        if (finite_values(trial_, false)) {
          any_finite = true;
          const double rn = residual(trial, trial_, &gauge_trial_).norm;
          if (rn <= (1.0 - o.armijo * alpha / scale) * r.norm) {
            accepted = true;
            break;
          }
        }
      }
      alpha *= o.backtrack;
      if (alpha < o.min_step_length * scale) break;
    }
    if (!accepted) {
      if (o.line_search && !any_finite)
        return fail(NewtonStatus::nan_detected,
                    "every line-search trial was non-finite at iteration " + std::to_string(it));
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s at iteration %d (alpha down to %.3g)",
                    o.line_search ? "no sufficient decrease of the merit function"
                                  : "non-finite full step",
                    it, alpha);
      return fail(o.line_search ? NewtonStatus::line_search_failed : NewtonStatus::nan_detected, buf);
    }
    assemble_at(trial, full, true, values_, gauge_values_);
    if (!finite_values(values_, true))
      return fail(NewtonStatus::nan_detected,
                  "non-finite gradient or Hessian after the step of iteration " + std::to_string(it));
    current = std::move(trial);
    r = residual(current, values_, gv);
    row = NewtonIteration{};
    row.step_length = alpha;
    row.step_norm = alpha * dx_inf;
    row.shift = step.shift;
    row.linear_seconds = step.seconds;
    row.factorizations = step.factorizations;
    row.line_search_trials = trials;
  }
}

}  // namespace memshell::solver
