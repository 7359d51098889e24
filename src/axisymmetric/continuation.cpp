#include "memshell/axisymmetric/continuation.h"

#include <Eigen/SparseLU>
#include <cmath>

#include "memshell/axisymmetric/mesh_refinement.h"
#include "memshell/core/error.h"

namespace memshell::axisymmetric {

namespace {

/// Weights of the arc-length inner product (header comment).
Eigen::VectorXd weights(const BvpSolution& s) {
  const Eigen::Index m = s.Y.size();
  Eigen::VectorXd w = Eigen::VectorXd::Constant(m + s.p.size(), 1.0 / static_cast<double>(m));
  w.tail(s.p.size()).setOnes();
  return w;
}

Eigen::VectorXd normalized(const Eigen::VectorXd& v, const Eigen::VectorXd& w) {
  return v / std::sqrt(v.dot(w.cwiseProduct(v)));
}

/// The exact tangent at a regular point: J_x xdot = -J_mu with mu dot = 1, W-normalised.
Eigen::VectorXd exact_tangent(const BvpSystem& sys, const BvpSolution& s, double direction) {
  Eigen::VectorXd R;
  Eigen::SparseMatrix<double> J;
  collocation_residual(sys, s, fix_load_row(s.p[1]), R, &J);
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(J);
  if (lu.info() != Eigen::Success)
    throw ConvergenceError("continuation: singular Jacobian at the first point");
  Eigen::VectorXd e = Eigen::VectorXd::Zero(R.size());
  e[R.size() - 1] = 1.0;
  const Eigen::VectorXd t = lu.solve(e);
  return (direction >= 0.0 ? 1.0 : -1.0) * normalized(t, weights(s));
}

ExtraRows arc_length_row(const Eigen::VectorXd& tau_w, const Eigen::VectorXd& x_pred) {
  return [tau_w, x_pred](const Eigen::VectorXd& x, Eigen::VectorXd& r, Eigen::MatrixXd& drdx) {
    r.resize(1);
    r[0] = tau_w.dot(x - x_pred);
    drdx = tau_w.transpose();
  };
}

CurvePoint point_of(const ScaledProblem& sp, const BvpSolution& b, int iterations, double err) {
  const Solution s = to_physical(sp, b);
  CurvePoint c;
  c.load = to_physical_load(sp, b.p[1]);
  c.axial_force = s.axial_force;
  c.inner_height = s.z[0];
  c.total_energy = s.total_energy;
  c.bending_energy = s.bending_energy;
  c.arc_length = s.arc_length;
  c.area = s.area;
  c.max_error = err;
  c.nodes = s.nodes;
  c.newton_iterations = iterations;
  return c;
}

}  // namespace

Curve trace_load(const Problem& problem, Load load, const ContinuationOptions& opt) {
  validate_load(problem, load);
  const Problem first = with_load(problem, load, opt.start);
  const ScaledProblem sp = scale_problem(first, load);
  const BvpSystem sys = make_shape_system(sp);
  AdaptiveOptions ao;
  ao.tolerance = opt.solve.tolerance;
  ao.max_nodes = opt.solve.max_nodes;
  ao.newton = opt.solve.newton;

  Curve curve;
  BvpSolution x = initial_guess(sp, std::max(opt.solve.initial_nodes, 3));
  const AdaptiveReport r0 = solve_adaptive(sys, fix_load_row(x.p[1]), ao, x);
  if (!r0.converged)
    throw ConvergenceError("continuation: the first point (" + load_name(load) + " = " +
                               std::to_string(opt.start) +
                               ") did not converge from the built-in guess",
                           0, r0.residual);
  curve.points.push_back(point_of(sp, x, r0.newton_iterations, r0.max_error));
  if (opt.keep_solutions) curve.solutions.push_back(to_physical(sp, x));

  const double mu_stop = to_scaled_load(sp, opt.stop);
  const double dir = mu_stop >= x.p[1] ? 1.0 : -1.0;
  const double step0 = opt.step > 0.0 ? opt.step : std::abs(mu_stop - x.p[1]) / 40.0;
  const double max_step = opt.max_step > 0.0 ? opt.max_step : 4.0 * step0;
  const double min_step = opt.min_step > 0.0 ? opt.min_step : step0 / 1000.0;
  double ds = step0;
  Eigen::VectorXd tau = exact_tangent(sys, x, dir);
  BvpSolution prev;  // the previous point, on x's mesh (for the secant)
  bool have_prev = false;

  while (static_cast<int>(curve.points.size()) < opt.max_points) {
    if (have_prev) tau = normalized(flatten(x) - flatten(prev), weights(x));
    const Eigen::VectorXd w = weights(x);
    const Eigen::VectorXd x0 = flatten(x);
    BvpSolution trial = x;
    NewtonReport nr;
    for (;;) {
      const Eigen::VectorXd x_pred = x0 + ds * tau;
      unflatten(x_pred, trial);
      nr = newton_collocation(sys, arc_length_row(w.cwiseProduct(tau), x_pred), opt.solve.newton,
                              trial);
      if (nr.converged) break;
      ds *= 0.5;
      if (ds < min_step) {
        curve.reason = "the corrector failed down to the minimum step at " + load_name(load) +
                       " = " + std::to_string(to_physical_load(sp, x.p[1]));
        curve.last = to_physical(sp, x);
        curve.last.converged = true;
        return curve;
      }
    }
    int iterations = nr.iterations;
    // Past the stop value: land on it exactly by a solve at fixed load.
    const bool crosses = (x.p[1] - mu_stop) * (trial.p[1] - mu_stop) <= 0.0 && trial.p[1] != x.p[1];
    const bool past = crosses && static_cast<int>(curve.limit_points.size()) >= opt.limit_points;
    if (past) trial.p[1] = mu_stop;
    double err = collocation_error(sys, trial).maxCoeff();
    if (past || err > ao.tolerance) {
      const AdaptiveReport ar = solve_adaptive(sys, fix_load_row(trial.p[1]), ao, trial);
      iterations += ar.newton_iterations;
      err = ar.max_error;
      if (!ar.converged) {
        ds *= 0.5;
        if (ds < min_step) {
          curve.reason = "mesh refinement failed at " + load_name(load);
          break;
        }
        continue;
      }
    }
    prev = trial.nodes() == x.nodes() && (trial.t - x.t).norm() == 0.0
               ? x
               : interpolate_solution(sys, x, trial.t);
    have_prev = true;
    x = trial;
    curve.points.push_back(point_of(sp, x, iterations, err));
    if (opt.keep_solutions) curve.solutions.push_back(to_physical(sp, x));
    const size_t n = curve.points.size();
    if (n >= 3) {
      const double d1 = curve.points[n - 2].load - curve.points[n - 3].load;
      const double d2 = curve.points[n - 1].load - curve.points[n - 2].load;
      if (d1 * d2 < 0.0) curve.limit_points.push_back(static_cast<int>(n) - 2);
    }
    if (past) {
      curve.reached_stop = true;
      break;
    }
    if (opt.adaptive_step) {
      if (nr.iterations <= 3)
        ds = std::min(1.5 * ds, max_step);
      else if (nr.iterations >= 8)
        ds *= 0.7;
    }
  }
  if (!curve.reached_stop && curve.reason.empty()) curve.reason = "max_points reached";
  curve.last = to_physical(sp, x);
  curve.last.converged = true;
  return curve;
}

}  // namespace memshell::axisymmetric
