#include "memshell/solver/kkt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace memshell::solver {

namespace {

double max_abs_diagonal(const assembly::SparsePattern& p, const Eigen::VectorXd& v) {
  double d = 0.0;
  for (int j = 0; j < p.size; ++j) {
    const int end = p.column_starts[j + 1];
    if (end > p.column_starts[j] && p.row_indices[end - 1] == j) d = std::max(d, std::abs(v[end - 1]));
  }
  return d;
}

/// y = K x for K stored as its upper triangle (pattern order), x with any number of columns.
Eigen::MatrixXd multiply_upper(const assembly::SparsePattern& p, const Eigen::VectorXd& v,
                               const Eigen::MatrixXd& x) {
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(x.rows(), x.cols());
  for (int j = 0; j < p.size; ++j)
    for (int e = p.column_starts[j]; e < p.column_starts[j + 1]; ++e) {
      const int i = p.row_indices[e];
      y.row(i) += v[e] * x.row(j);
      if (i != j) y.row(j) += v[e] * x.row(i);
    }
  return y;
}

struct Schur {
  Eigen::MatrixXd y;   // K^{-1} [r_x, C]  (q right-hand-side columns, then the m of C)
  Eigen::MatrixXd s;   // C^T K^{-1} C (m x m)
  int negative = 0;    // neg(S)
  bool singular = false;
};

/// r_x: n x q right-hand sides (one column for the Newton step).
Schur schur(const SparseCholesky& f, const Eigen::MatrixXd& c, const Eigen::MatrixXd& r_x,
            double tol) {
  const int n = static_cast<int>(r_x.rows());
  const int q = static_cast<int>(r_x.cols());
  const int m = static_cast<int>(c.cols());
  Eigen::MatrixXd rhs(n, m + q);
  rhs.leftCols(q) = r_x;
  rhs.rightCols(m) = c;
  Schur out;
  out.y = f.solve(rhs);
  if (m == 0) return out;
  out.s = c.transpose() * out.y.rightCols(m);
  out.s = 0.5 * (out.s + out.s.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out.s, Eigen::EigenvaluesOnly);
  const double smax = eig.eigenvalues().cwiseAbs().maxCoeff();
  for (int i = 0; i < m; ++i) {
    const double e = eig.eigenvalues()[i];
    if (!(std::abs(e) > tol * smax) || !std::isfinite(e)) out.singular = true;
    else if (e < 0) ++out.negative;
  }
  return out;
}

}  // namespace

KktSolver::KktSolver(const assembly::SparsePattern& pattern)
    : pattern_(pattern), llt_(pattern, FactorMethod::supernodal_llt) {}

KktSolver::~KktSolver() = default;

SparseCholesky& KktSolver::ldlt() {
  if (!ldlt_) ldlt_ = std::make_unique<SparseCholesky>(pattern_, FactorMethod::simplicial_ldlt);
  return *ldlt_;
}

KktSolution KktSolver::solve(const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                             const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_c,
                             const KktOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  KktSolution sol;
  const int m = static_cast<int>(c.cols());
  const double scale = std::max(1e-12, max_abs_diagonal(pattern_, k_values));
  const double tau_min = options.initial_shift * scale;
  bool saw_singular = false;

  auto finish = [&](const SparseCholesky& f, const Schur& sc, double tau, int reduced_neg) {
    sol.ok = true;
    sol.shift = tau;
    sol.reduced_negative = reduced_neg;
    if (m == 0) {
      sol.dx = -sc.y.col(0);
      sol.dlambda.resize(0);
    } else {
      // S dl = r_c - C^T K^{-1} r_x;  dx = -K^{-1} r_x - K^{-1} C dl
      const Eigen::VectorXd rhs = r_c - c.transpose() * sc.y.col(0);
      sol.dlambda = sc.s.ldlt().solve(rhs);
      sol.dx = -sc.y.col(0) - sc.y.rightCols(m) * sol.dlambda;
    }
    last_shift_ = tau;
  };

  // tau = the minimum shift (0 by default) first, then a geometric sequence starting near
  // the last successful shift.
  const double tau_floor = options.minimum_shift * scale;
  double tau = tau_floor;
  const int attempts = options.inertia_control ? options.max_shift_attempts : 0;
  for (int attempt = 0; attempt <= attempts; ++attempt) {
    if (attempt == 1)
      tau = std::max({tau_min, last_shift_ / 3.0, tau_floor * options.shift_growth});
    else if (attempt > 1) tau *= options.shift_growth;
    options.stop.throw_if_stopped();
    ++sol.factorizations;
    const FactorStatus st = llt_.factorize(k_values, tau);
    if (st == FactorStatus::failed) {
      sol.failure = "factorisation failed (non-finite Hessian or CHOLMOD error)";
      break;
    }
    if (st == FactorStatus::ok) {
      const Schur sc = schur(llt_, c, r_x, options.singular_tolerance);
      if (sc.singular) {  // dependent constraints: no shift of K helps
        sol.failure = "singular";
        break;
      }
      finish(llt_, sc, tau, 0);
      break;
    }
    // K + tau I not PD. Without constraints, under inertia control, only a larger shift
    // helps; otherwise the LDL^T tells whether the reduced Hessian is acceptable.
    if (m == 0 && options.inertia_control) continue;
    options.stop.throw_if_stopped();
    SparseCholesky& f = ldlt();
    ++sol.factorizations;
    if (f.factorize(k_values, tau) != FactorStatus::ok) {
      saw_singular = true;
      if (!options.inertia_control) break;
      continue;
    }
    const Schur sc = schur(f, c, r_x, options.singular_tolerance);
    if (sc.singular) {
      saw_singular = true;
      if (!options.inertia_control) break;
      continue;
    }
    const int reduced = f.inertia().negative - sc.negative;
    if (!options.inertia_control || reduced == 0) {
      finish(f, sc, tau, reduced);
      break;
    }
  }
  if (!sol.ok && sol.failure.empty())
    sol.failure = saw_singular || !options.inertia_control ? "singular" : "indefinite";
  sol.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sol;
}

KktColumns KktSolver::solve_columns(const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                                   const Eigen::MatrixXd& r_x, const Eigen::MatrixXd& r_c,
                                   double singular_tolerance) {
  const auto t0 = std::chrono::steady_clock::now();
  KktColumns out;
  const int m = static_cast<int>(c.cols());
  const int q = static_cast<int>(r_x.cols());
  // Supernodal LL^T where K is positive definite (then neg(K) = neg(S) = 0), else LDL^T.
  SparseCholesky* f = &llt_;
  FactorStatus st = llt_.factorize(k_values, 0.0);
  int negative_k = 0;
  if (st != FactorStatus::ok) {
    f = &ldlt();
    st = f->factorize(k_values, 0.0);
    negative_k = f->inertia().negative;
  }
  if (st != FactorStatus::ok) {
    out.failure = st == FactorStatus::failed ? "factorisation failed (non-finite Hessian or CHOLMOD error)"
                                             : "singular";
  } else {
    const Schur sc = schur(*f, c, r_x, singular_tolerance);
    if (sc.singular) {
      out.failure = "singular";
    } else {
      out.ok = true;
      out.reduced_negative = negative_k - sc.negative;
      const auto s_ldlt = sc.s.ldlt();
      // S dl = r_c - C^T K^{-1} r_x;  dx = -K^{-1} r_x - K^{-1} C dl  (column by column)
      auto apply = [&](const Eigen::MatrixXd& ky, const Eigen::MatrixXd& rc, Eigen::MatrixXd& dx,
                       Eigen::MatrixXd& dl) {
        if (m == 0) {
          dx = -ky;
          dl.resize(0, ky.cols());
          return;
        }
        dl = s_ldlt.solve(rc - c.transpose() * ky);
        dx = -ky - sc.y.rightCols(m) * dl;
      };
      apply(sc.y.leftCols(q), r_c, out.dx, out.dlambda);
      // Iterative refinement (two rounds at most): the LDL^T of an indefinite K has no
      // pivoting, so near a singular point its solves can lose digits; the residual of the
      // bordered system is cheap (one product with K) and one more solve repairs them.
      auto residual = [&](Eigen::MatrixXd& ex, Eigen::MatrixXd& ec) {
        ex = r_x + multiply_upper(pattern_, k_values, out.dx);
        if (m > 0) {
          ex += c * out.dlambda;
          ec = r_c + c.transpose() * out.dx;
        } else {
          ec.resize(0, q);
        }
        return std::sqrt(ex.squaredNorm() + ec.squaredNorm());
      };
      const double scale_r = std::max(std::sqrt(r_x.squaredNorm() + r_c.squaredNorm()),
                                      std::numeric_limits<double>::min());
      Eigen::MatrixXd ex, ec;
      double res = residual(ex, ec);
      for (int round = 0; round < 2 && res > 1e-14 * scale_r; ++round) {
        Eigen::MatrixXd cx, cl;
        apply(f->solve(ex), ec, cx, cl);
        const Eigen::MatrixXd dx0 = out.dx, dl0 = out.dlambda;
        out.dx += cx;
        if (m > 0) out.dlambda += cl;
        const double refined = residual(ex, ec);
        if (!(refined < res)) {  // no gain: keep the better solution
          out.dx = dx0;
          out.dlambda = dl0;
          break;
        }
        res = refined;
      }
      out.relative_residual = res / scale_r;
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

ConstrainedInertia KktSolver::constrained_inertia(const Eigen::VectorXd& k_values,
                                                  const Eigen::MatrixXd& c,
                                                  double singular_tolerance) {
  ConstrainedInertia out;
  const int m = static_cast<int>(c.cols());
  // PD fast path: LL^T succeeds => neg(K) = 0 and S PD, so the reduced Hessian is PD.
  if (llt_.factorize(k_values, 0.0) == FactorStatus::ok) {
    out.hessian.positive = llt_.size();
    if (m == 0) {
      out.negative = 0;
      return out;
    }
    const Schur sc = schur(llt_, c, Eigen::VectorXd::Zero(llt_.size()), singular_tolerance);
    if (!sc.singular) out.negative = 0;
    return out;
  }
  SparseCholesky& f = ldlt();
  const FactorStatus st = f.factorize(k_values, 0.0);
  out.hessian = f.inertia();
  if (st != FactorStatus::ok) return out;
  if (m == 0) {
    out.negative = out.hessian.negative;
    return out;
  }
  const Schur sc = schur(f, c, Eigen::VectorXd::Zero(f.size()), singular_tolerance);
  if (!sc.singular) out.negative = out.hessian.negative - sc.negative;
  return out;
}

}  // namespace memshell::solver
