#include "memshell/axisymmetric/mesh_refinement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace memshell::axisymmetric {

namespace {

struct Slopes {
  std::vector<Eigen::VectorXd> f;
};

Slopes slopes(const BvpSystem& sys, const BvpSolution& s) {
  Slopes out;
  const int N = s.nodes() - 1;
  out.f.resize(N + 1);
  Eigen::MatrixXd fy, fp;
  for (int i = 0; i <= N; ++i) {
    const Where w = i == 0 ? Where::left_end : (i == N ? Where::right_end : Where::interior);
    sys.rhs(s.t[i], s.Y.col(i), s.p, w, out.f[i], fy, fp);
  }
  return out;
}

/// Hermite cubic on interval i at local coordinate th in [0, 1]: value and d/dt.
void hermite(const BvpSolution& s, const Slopes& sl, int i, double th, Eigen::VectorXd& S,
             Eigen::VectorXd& dS) {
  const double h = s.t[i + 1] - s.t[i];
  const double t2 = th * th, t3 = t2 * th;
  S = (2 * t3 - 3 * t2 + 1) * s.Y.col(i) + (t3 - 2 * t2 + th) * h * sl.f[i] +
      (-2 * t3 + 3 * t2) * s.Y.col(i + 1) + (t3 - t2) * h * sl.f[i + 1];
  dS = ((6 * t2 - 6 * th) * s.Y.col(i) + (-6 * t2 + 6 * th) * s.Y.col(i + 1)) / h +
       (3 * t2 - 4 * th + 1) * sl.f[i] + (3 * t2 - 2 * th) * sl.f[i + 1];
}

}  // namespace

Eigen::VectorXd collocation_error(const BvpSystem& sys, const BvpSolution& s) {
  const int N = s.nodes() - 1;
  const Slopes sl = slopes(sys, s);
  Eigen::VectorXd err(N);
  const double c = std::sqrt(21.0) / 14.0;
  Eigen::VectorXd S, dS, f;
  Eigen::MatrixXd fy, fp;
  for (int i = 0; i < N; ++i) {
    double e = 0.0;
    for (double th : {0.5 - c, 0.5 + c}) {
      hermite(s, sl, i, th, S, dS);
      sys.rhs(s.t[i] + th * (s.t[i + 1] - s.t[i]), S, s.p, Where::interior, f, fy, fp);
      e = std::max(e, ((dS - f).array().abs() / (1.0 + f.array().abs())).maxCoeff());
    }
    err[i] = std::isfinite(e) ? e : 1e300;
  }
  return err;
}

BvpSolution interpolate_solution(const BvpSystem& sys, const BvpSolution& s,
                                 const Eigen::VectorXd& t_new) {
  const Slopes sl = slopes(sys, s);
  BvpSolution out;
  out.t = t_new;
  out.p = s.p;
  out.Y.resize(s.Y.rows(), t_new.size());
  const int N = s.nodes() - 1;
  int i = 0;
  Eigen::VectorXd S, dS;
  for (Eigen::Index k = 0; k < t_new.size(); ++k) {
    while (i < N - 1 && t_new[k] > s.t[i + 1]) ++i;
    const double th = std::clamp((t_new[k] - s.t[i]) / (s.t[i + 1] - s.t[i]), 0.0, 1.0);
    hermite(s, sl, i, th, S, dS);
    out.Y.col(k) = S;
  }
  return out;
}

BvpSolution refine_solution(const BvpSystem& sys, const BvpSolution& s, const Eigen::VectorXd& err,
                            double tol) {
  std::vector<double> t;
  t.reserve(2 * s.nodes());
  for (int i = 0; i + 1 < s.nodes(); ++i) {
    t.push_back(s.t[i]);
    if (err[i] <= tol) continue;
    // The residual falls as h^3: split into k parts so that it lands below tol (at most 4).
    const int k = std::clamp(static_cast<int>(std::ceil(std::cbrt(err[i] / tol) * 1.1)), 2, 4);
    for (int j = 1; j < k; ++j) t.push_back(s.t[i] + (s.t[i + 1] - s.t[i]) * j / k);
  }
  t.push_back(s.t[s.nodes() - 1]);
  return interpolate_solution(sys, s, Eigen::Map<Eigen::VectorXd>(t.data(), t.size()));
}

AdaptiveReport solve_adaptive(const BvpSystem& sys, const ExtraRows& extra,
                              const AdaptiveOptions& opt, BvpSolution& s) {
  AdaptiveReport rep;
  for (;;) {
    const NewtonReport nr = newton_collocation(sys, extra, opt.newton, s);
    rep.newton_iterations += nr.iterations;
    rep.residual = nr.residual;
    if (!nr.converged) return rep;
    const Eigen::VectorXd err = collocation_error(sys, s);
    rep.max_error = err.maxCoeff();
    if (rep.max_error <= opt.tolerance) {
      rep.converged = true;
      return rep;
    }
    if (rep.refinements >= opt.max_refinements) return rep;
    BvpSolution finer = refine_solution(sys, s, err, opt.tolerance);
    if (finer.nodes() > opt.max_nodes) return rep;
    s = std::move(finer);
    ++rep.refinements;
  }
}

}  // namespace memshell::axisymmetric
