#include "memshell/axisymmetric/continuation.h"

#include <Eigen/SparseLU>
#include <cmath>
#include <utility>

#include "memshell/axisymmetric/measures.h"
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

CurvePoint point_of(const ScaledProblem& sp, const Solution& s, double mu, int iterations,
                    double err) {
  CurvePoint c;
  c.load = to_physical_load(sp, mu);
  c.axial_force = s.axial_force;
  c.inner_height = s.z[0];
  c.total_energy = s.total_energy;
  c.bending_energy = s.bending_energy;
  c.arc_length = s.arc_length;
  c.area = s.area;
  c.max_error = err;
  c.neck_radius = neck_radius(s);
  c.nodes = s.nodes;
  c.newton_iterations = iterations;
  return c;
}

/// The path of one load on one scaled problem: the points after the first one.
class Path {
 public:
  Path(const ScaledProblem& sp, const ContinuationOptions& opt, const PointCallback& on_point)
      : sp_(sp), sys_(make_shape_system(sp)), opt_(opt), on_point_(on_point) {
    ao_.tolerance = opt.solve.tolerance;
    ao_.max_nodes = opt.solve.max_nodes;
    ao_.newton = opt.solve.newton;
  }

  /// Solves the first point from `x` (a guess at the start load); false if it fails.
  bool first(BvpSolution& x) {
    const AdaptiveReport r = solve_adaptive(sys_, fix_load_row(x.p[1]), ao_, x);
    residual_ = r.residual;
    return r.converged && add(x, r.newton_iterations, r.max_error);
  }

  void follow(BvpSolution x);

  Curve curve;
  double residual_ = 0.0;

 private:
  /// Records a converged point; false when the path ends there (pinch, callback).
  bool add(const BvpSolution& x, int iterations, double err);

  const ScaledProblem& sp_;
  const BvpSystem sys_;
  const ContinuationOptions& opt_;
  const PointCallback& on_point_;
  AdaptiveOptions ao_;
};

bool Path::add(const BvpSolution& x, int iterations, double err) {
  Solution s = to_physical(sp_, x);
  s.converged = true;
  s.max_error = err;
  s.newton_iterations = iterations;
  const CurvePoint c = point_of(sp_, s, x.p[1], iterations, err);
  curve.points.push_back(c);
  const size_t n = curve.points.size();
  if (n >= 3) {
    const double d1 = curve.points[n - 2].load - curve.points[n - 3].load;
    const double d2 = curve.points[n - 1].load - curve.points[n - 2].load;
    if (d1 * d2 < 0.0) curve.limit_points.push_back(static_cast<int>(n) - 2);
  }
  if (opt_.keep_solutions) curve.solutions.push_back(s);
  const bool pinched = opt_.pinch_radius > 0.0 && c.neck_radius < opt_.pinch_radius;
  const bool go_on = !on_point_ || on_point_(c, s);
  curve.last = std::move(s);
  if (pinched) {
    curve.pinched = true;
    curve.pinch_load = c.load;
    if (n >= 2 && std::isfinite(curve.points[n - 2].neck_radius) &&
        curve.points[n - 2].neck_radius != c.neck_radius) {
      const CurvePoint& b = curve.points[n - 2];
      curve.pinch_load = c.load - c.neck_radius * (c.load - b.load) / (c.neck_radius - b.neck_radius);
    }
    curve.reason = "the neck closed to " + std::to_string(c.neck_radius) + " nm at " +
                   load_name(sp_.load) + " = " + std::to_string(c.load);
    return false;
  }
  if (!go_on) {
    curve.stopped = true;
    curve.reason = "stopped by the caller at " + load_name(sp_.load) + " = " +
                   std::to_string(c.load);
    return false;
  }
  return true;
}

void Path::follow(BvpSolution x) {
  const double mu_stop = to_scaled_load(sp_, opt_.stop);
  const double dir = mu_stop >= x.p[1] ? 1.0 : -1.0;
  const double step0 = opt_.step > 0.0 ? opt_.step : std::abs(mu_stop - x.p[1]) / 40.0;
  const double max_step = opt_.max_step > 0.0 ? opt_.max_step : 4.0 * step0;
  const double min_step = opt_.min_step > 0.0 ? opt_.min_step : step0 / 1000.0;
  double ds = step0;
  Eigen::VectorXd tau = exact_tangent(sys_, x, dir);
  BvpSolution prev;  // the previous point, on x's mesh (for the secant)
  bool have_prev = false;

  while (static_cast<int>(curve.points.size()) < opt_.max_points) {
    if (have_prev) tau = normalized(flatten(x) - flatten(prev), weights(x));
    const Eigen::VectorXd w = weights(x);
    const Eigen::VectorXd x0 = flatten(x);
    BvpSolution trial = x;
    NewtonReport nr;
    for (;;) {
      const Eigen::VectorXd x_pred = x0 + ds * tau;
      unflatten(x_pred, trial);
      nr = newton_collocation(sys_, arc_length_row(w.cwiseProduct(tau), x_pred), opt_.solve.newton,
                              trial);
      if (nr.converged) break;
      ds *= 0.5;
      if (ds < min_step) {
        curve.reason = "the corrector failed down to the minimum step at " + load_name(sp_.load) +
                       " = " + std::to_string(to_physical_load(sp_, x.p[1]));
        return;
      }
    }
    int iterations = nr.iterations;
    // Past the stop value: land on it exactly by a solve at fixed load.
    const bool crosses = (x.p[1] - mu_stop) * (trial.p[1] - mu_stop) <= 0.0 && trial.p[1] != x.p[1];
    const bool past = crosses && static_cast<int>(curve.limit_points.size()) >= opt_.limit_points;
    if (past) trial.p[1] = mu_stop;
    double err = collocation_error(sys_, trial).maxCoeff();
    if (past || err > ao_.tolerance) {
      const AdaptiveReport ar = solve_adaptive(sys_, fix_load_row(trial.p[1]), ao_, trial);
      iterations += ar.newton_iterations;
      err = ar.max_error;
      if (!ar.converged) {
        ds *= 0.5;
        if (ds < min_step) {
          curve.reason = "mesh refinement failed at " + load_name(sp_.load);
          return;
        }
        continue;
      }
    }
    prev = trial.nodes() == x.nodes() && (trial.t - x.t).norm() == 0.0
               ? x
               : interpolate_solution(sys_, x, trial.t);
    have_prev = true;
    x = trial;
    if (!add(x, iterations, err)) return;
    if (past) {
      curve.reached_stop = true;
      return;
    }
    if (opt_.adaptive_step) {
      if (nr.iterations <= 3)
        ds = std::min(1.5 * ds, max_step);
      else if (nr.iterations >= 8)
        ds *= 0.7;
    }
  }
  curve.reason = "max_points reached";
}

Curve trace(const Problem& problem, Load load, const Solution* start,
            const ContinuationOptions& opt, const PointCallback& on_point) {
  validate_load(problem, load);
  const Problem first = with_load(problem, load, opt.start);
  const ScaledProblem sp = scale_problem(first, load);
  Path path(sp, opt, on_point);
  BvpSolution x;
  if (start) {
    x = to_scaled(sp, *start);
    x.p[1] = to_scaled_load(sp, opt.start);
  } else {
    x = initial_guess(sp, std::max(opt.solve.initial_nodes, 3));
  }
  if (!path.first(x)) {
    if (!path.curve.points.empty()) return std::move(path.curve);  // pinched or stopped
    throw ConvergenceError("continuation: the first point (" + load_name(load) + " = " +
                               std::to_string(opt.start) + ") did not converge from " +
                               (start ? "the given solution" : "the built-in guess"),
                           0, path.residual_);
  }
  path.follow(x);
  return std::move(path.curve);
}

}  // namespace

Curve trace_load(const Problem& problem, Load load, const ContinuationOptions& opt,
                 const PointCallback& on_point) {
  return trace(problem, load, nullptr, opt, on_point);
}

Curve trace_load(const Problem& problem, Load load, const Solution& start,
                 const ContinuationOptions& opt, const PointCallback& on_point) {
  return trace(problem, load, &start, opt, on_point);
}

}  // namespace memshell::axisymmetric
