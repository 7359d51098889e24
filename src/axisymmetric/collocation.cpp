#include "memshell/axisymmetric/collocation.h"

#include <Eigen/SparseLU>
#include <cmath>
#include <vector>

#include "memshell/core/error.h"

namespace memshell::axisymmetric {

Eigen::VectorXd flatten(const BvpSolution& s) {
  const Eigen::Index n = s.Y.rows(), m = s.Y.cols();
  Eigen::VectorXd x(n * m + s.p.size());
  x.head(n * m) = Eigen::Map<const Eigen::VectorXd>(s.Y.data(), n * m);
  x.tail(s.p.size()) = s.p;
  return x;
}

void unflatten(const Eigen::VectorXd& x, BvpSolution& s) {
  const Eigen::Index n = s.Y.rows(), m = s.Y.cols();
  s.Y = Eigen::Map<const Eigen::MatrixXd>(x.data(), n, m);
  s.p = x.tail(s.p.size());
}

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;

void add_block(Triplets& T, Eigen::Index row, Eigen::Index col, const Eigen::MatrixXd& B) {
  for (Eigen::Index j = 0; j < B.cols(); ++j)
    for (Eigen::Index i = 0; i < B.rows(); ++i)
      if (B(i, j) != 0.0) T.emplace_back(row + i, col + j, B(i, j));
}

Where where_of(int i, int last) {
  return i == 0 ? Where::left_end : (i == last ? Where::right_end : Where::interior);
}

}  // namespace

void collocation_residual(const BvpSystem& sys, const BvpSolution& s, const ExtraRows& extra,
                          Eigen::VectorXd& R, Eigen::SparseMatrix<double>* J, Eigen::MatrixXd* C) {
  const int n = sys.n, np = sys.n_params, N = s.nodes() - 1;
  const Eigen::Index size = static_cast<Eigen::Index>(n) * (N + 1) + np;
  const Eigen::Index pcol = static_cast<Eigen::Index>(n) * (N + 1);
  R.setZero(size);
  if (C) C->resize(0, 0);
  Triplets T;
  if (J) T.reserve(static_cast<size_t>(N) * (3 * n * n + 2 * n * np) + 4 * n * n);

  // Boundary rows first.
  Eigen::VectorXd g;
  Eigen::MatrixXd ga, gb, gp;
  sys.bc(s.Y.col(0), s.Y.col(N), s.p, g, ga, gb, gp);
  const Eigen::Index m_bc = g.size();
  R.head(m_bc) = g;
  if (J) {
    add_block(T, 0, 0, ga);
    add_block(T, 0, static_cast<Eigen::Index>(n) * N, gb);
    add_block(T, 0, pcol, gp);
  }

  // f and its Jacobians at every mesh point, once.
  std::vector<Eigen::VectorXd> f(N + 1);
  std::vector<Eigen::MatrixXd> fy(N + 1), fp(N + 1);
  for (int i = 0; i <= N; ++i) sys.rhs(s.t[i], s.Y.col(i), s.p, where_of(i, N), f[i], fy[i], fp[i]);

  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd fm;
  Eigen::MatrixXd Jm, Pm;
  for (int i = 0; i < N; ++i) {
    const double h = s.t[i + 1] - s.t[i];
    const Eigen::VectorXd ym = 0.5 * (s.Y.col(i) + s.Y.col(i + 1)) - h / 8.0 * (f[i + 1] - f[i]);
    sys.rhs(s.t[i] + 0.5 * h, ym, s.p, Where::interior, fm, Jm, Pm);
    const Eigen::Index row = m_bc + static_cast<Eigen::Index>(n) * i;
    R.segment(row, n) = s.Y.col(i + 1) - s.Y.col(i) - h / 6.0 * (f[i] + 4.0 * fm + f[i + 1]);
    if (!J) continue;
    const Eigen::MatrixXd dym_a = 0.5 * I + h / 8.0 * fy[i];
    const Eigen::MatrixXd dym_b = 0.5 * I - h / 8.0 * fy[i + 1];
    add_block(T, row, static_cast<Eigen::Index>(n) * i, -I - h / 6.0 * (fy[i] + 4.0 * Jm * dym_a));
    add_block(T, row, static_cast<Eigen::Index>(n) * (i + 1),
              I - h / 6.0 * (fy[i + 1] + 4.0 * Jm * dym_b));
    if (np > 0) {
      const Eigen::MatrixXd dym_p = -h / 8.0 * (fp[i + 1] - fp[i]);
      add_block(T, row, pcol, -h / 6.0 * (fp[i] + 4.0 * (Pm + Jm * dym_p) + fp[i + 1]));
    }
  }

  // The caller's rows close the system.
  const Eigen::Index m_extra = size - m_bc - static_cast<Eigen::Index>(n) * N;
  if (m_extra > 0) {
    if (!extra)
      throw Error(
          "collocation: the boundary conditions leave rows open but no extra rows were given");
    Eigen::VectorXd r;
    Eigen::MatrixXd drdx;
    extra(flatten(s), r, drdx);
    if (r.size() != m_extra)
      throw Error("collocation: the extra rows do not close the system (" +
                  std::to_string(r.size()) + " given, " + std::to_string(m_extra) + " needed)");
    R.tail(m_extra) = r;
    const bool surrogate = J && C && m_extra == 1;
    if (J && !surrogate) add_block(T, size - m_extra, 0, drdx);
    if (surrogate) {
      *C = drdx;
      Eigen::Index k;
      drdx.row(0).cwiseAbs().maxCoeff(&k);
      T.emplace_back(size - 1, k, drdx(0, k));
    }
  } else if (m_extra < 0) {
    throw Error("collocation: more boundary conditions than unknowns");
  }
  if (J) {
    J->resize(size, size);
    J->setFromTriplets(T.begin(), T.end());
  }
}

NewtonReport newton_collocation(const BvpSystem& sys, const ExtraRows& extra,
                                const NewtonOptions& opt, BvpSolution& s) {
  NewtonReport rep;
  Eigen::VectorXd R, Rt;
  Eigen::SparseMatrix<double> J;
  Eigen::MatrixXd C;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  collocation_residual(sys, s, extra, R, &J, &C);
  for (rep.iterations = 0; rep.iterations < opt.max_iterations; ++rep.iterations) {
    rep.residual = R.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(rep.residual)) return rep;
    // The pattern changes with the mesh only, but one sparse LU per iteration is cheap at
    // these sizes (a few thousand unknowns), so the symbolic step is not reused.
    lu.compute(J);
    if (lu.info() != Eigen::Success) return rep;
    Eigen::VectorXd dx = lu.solve(-R);
    if (C.rows() == 1) {
      // J_true = J + e_last v^T with v = (row of C) - (its surrogate entry).
      const Eigen::Index last = R.size() - 1;
      Eigen::VectorXd v = C.row(0).transpose();
      Eigen::Index k;
      v.cwiseAbs().maxCoeff(&k);
      v[k] = 0.0;
      Eigen::VectorXd e = Eigen::VectorXd::Zero(R.size());
      e[last] = 1.0;
      const Eigen::VectorXd w = lu.solve(e);
      const double denom = 1.0 + v.dot(w);
      if (!(std::abs(denom) > 1e-14)) return rep;
      dx -= w * (v.dot(dx) / denom);
    }
    if (!dx.allFinite()) return rep;
    const Eigen::VectorXd x0 = flatten(s);
    const double r0 = R.norm();
    // Backtracking on |R|_2: accept the first step that lowers it (full steps near the root).
    double alpha = 1.0;
    BvpSolution trial = s;
    bool accepted = false;
    for (int k = 0; k < 12; ++k, alpha *= 0.5) {
      unflatten(x0 + alpha * dx, trial);
      collocation_residual(sys, trial, extra, Rt, nullptr);
      if (Rt.allFinite() && Rt.norm() < (1.0 - 1e-4 * alpha) * r0) {
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      // No decrease: near the root round-off dominates; accept convergence if already tiny.
      rep.converged = rep.residual < opt.tolerance * 10.0;
      return rep;
    }
    s = trial;
    collocation_residual(sys, s, extra, R, &J, &C);
    // Converged when the step is negligible and the residual small (a tiny damped step with a
    // large residual is stagnation, not convergence), or the residual is far below tolerance.
    const double step = alpha * dx.lpNorm<Eigen::Infinity>() / (1.0 + x0.lpNorm<Eigen::Infinity>());
    const double res = R.lpNorm<Eigen::Infinity>();
    if ((step < opt.tolerance && res < 1e-6) || res < 1e-3 * opt.tolerance) {
      rep.residual = res;
      rep.converged = true;
      ++rep.iterations;
      return rep;
    }
  }
  rep.residual = R.lpNorm<Eigen::Infinity>();
  return rep;
}

}  // namespace memshell::axisymmetric
