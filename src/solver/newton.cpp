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

/// The log row of a step before its length is known (a rejected step keeps it so).
NewtonIteration step_row(const KktSolution& step, int trials) {
  NewtonIteration row;
  row.shift = step.shift;
  row.linear_seconds = step.seconds;
  row.factorizations = step.factorizations;
  row.line_search_trials = trials;
  return row;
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
  // The merit's penalty and the trust region's shift over the whole solve. A rejected
  // trust-region step leaves the state as it is and the next iteration solves with a
  // larger shift.
  Globalisation glob;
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
    if (o.trust_region) linear.minimum_shift = glob.tr_shift;
    KktSolution step = newton_step(r, linear, deta);
    if (!step.ok)
      return fail(NewtonStatus::singular, "linear system " + step.failure + " at iteration " +
                                              std::to_string(it));
    if (!step.dx.allFinite() || !step.dlambda.allFinite() || !deta.allFinite())
      return fail(NewtonStatus::nan_detected, "non-finite Newton step at iteration " + std::to_string(it));
    double scale = 1.0;
    const double dx_inf = step.dx.lpNorm<Eigen::Infinity>();
    if (o.max_step_norm > 0.0 && dx_inf > o.max_step_norm) scale = o.max_step_norm / dx_inf;

    // Line search or trust region on the merit function (newton_line_search.cpp).
    StepOutcome outcome = judge_step(r, step, deta, scale, ref, it, current, glob);
    if (outcome.kind == StepOutcome::Kind::failed) return fail(outcome.status, outcome.message);
    rejected = outcome.kind == StepOutcome::Kind::rejected;
    row = step_row(step, outcome.trials);
    if (rejected) continue;
    const double alpha = outcome.alpha;
    assembly::State& trial = outcome.trial;
    assemble_at(trial, full, true, values_, gauge_values_);
    if (!finite_values(values_, true))
      return fail(NewtonStatus::nan_detected,
                  "non-finite gradient or Hessian after the step of iteration " + std::to_string(it));
    current = std::move(trial);
    r = residual(current, values_, gv);
    row.step_length = alpha;
    row.step_norm = alpha * dx_inf;
  }
}

}  // namespace memshell::solver
