#include "memshell/solver/kkt_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "memshell/core/error.h"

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

/// r_x: n x q right-hand sides (one column for the Newton step). F: SparseCholesky or
/// SparseLdlt (both solve (K + tau I) X = B).
template <class F>
Schur schur(const F& f, const Eigen::MatrixXd& c, const Eigen::MatrixXd& r_x,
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

KktSolver::KktSolver(const assembly::SparsePattern& pattern, int embedded_constraints,
                     std::vector<int> order, LinearBackend backend)
    : pattern_(pattern), embedded_(embedded_constraints), order_(std::move(order)),
      backend_(backend) {
  // A bordered matrix is indefinite by construction: only the LDL^T takes it. The
  // distributed backend has only the LDL^T (header comment).
  if (embedded_ == 0 && backend_ == LinearBackend::serial)
    llt_ = std::make_unique<SparseCholesky>(pattern, FactorMethod::supernodal_llt);
  else if (backend_ == LinearBackend::petsc)
    ldlt_ = make_ldlt(pattern_, backend_, order_);  // collective: analysed by all at once
}

KktSolver::~KktSolver() = default;

SymmetricFactorization& KktSolver::ldlt() {
  if (!ldlt_) ldlt_ = make_ldlt(pattern_, backend_, order_);
  return *ldlt_;
}

bool KktSolver::try_llt_first(double tau) const {
  return llt_ && !(tau <= indefinite_shift_);
}

void KktSolver::note_inertia(double tau, bool positive_definite) {
  if (!positive_definite) indefinite_shift_ = std::max(indefinite_shift_, tau);
  else if (tau <= indefinite_shift_) indefinite_shift_ = -1.0;  // K has changed: forget
}

double KktSolver::first_shift(double tau_floor, double tau_min, bool inertia_control,
                              double residual) const {
  // Root finding takes the exact step; the trust region asks for its own regularisation.
  if (!inertia_control || tau_floor > 0.0) return tau_floor;
  // The start falls at least as fast as the residual, so that near a minimum tau = O(|F|)
  // and the shifted steps still converge quadratically (Yamashita & Fukushima 2001).
  double start = next_shift_;
  if (last_residual_ > 0.0 && residual < last_residual_) start *= residual / last_residual_;
  return start < tau_min ? 0.0 : start;
}

KktSolution KktSolver::solve(const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                             const Eigen::VectorXd& r_x, const Eigen::VectorXd& r_c,
                             const KktOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  KktSolution sol;
  const int m = static_cast<int>(c.cols());
  const double scale = std::max(1e-12, max_abs_diagonal(pattern_, k_values));  // (H's: J's is 0)
  const double tau_min = options.initial_shift * scale;
  const double tau_floor = options.minimum_shift * scale;
  bool saw_singular = false;

  auto finish = [&](const Schur& sc, double tau, int reduced_neg, bool first_try) {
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
    // The next search starts here; it starts lower only when this shift was not raised
    // (header comment), so a steady shift costs one factorisation per step.
    if (tau > tau_floor) next_shift_ = first_try ? tau / options.shift_decrease : tau;
    else if (tau_floor == 0.0) next_shift_ = 0.0;
  };

  const double residual = std::sqrt(r_x.squaredNorm() + r_c.squaredNorm());
  double tau = first_shift(tau_floor, tau_min, options.inertia_control, residual);
  last_residual_ = residual;
  const double first_tau = tau;
  const int attempts = options.inertia_control ? options.max_shift_attempts : 0;
  // IPOPT's inertia correction: from zero to tau_min; when the search started from zero
  // (no shift needed lately), the first raise of a nonzero shift is by first_shift_growth,
  // otherwise every raise is by shift_growth.
  bool first_raise = first_tau == 0.0;
  // After one failed LL^T the LDL^T alone tries the larger shifts of this search: its
  // inertia shows K + tau I positive definite as well.
  bool llt_failed = false;
  for (int attempt = 0; attempt <= attempts; ++attempt) {
    if (attempt > 0) {
      if (tau < tau_min) {
        tau = tau_min;
      } else {
        tau *= first_raise ? options.first_shift_growth : options.shift_growth;
        first_raise = false;
      }
    }
    const bool first_try = attempt == 0;
    // The supernodal LL^T first unless K + tau I was just seen indefinite at a shift at
    // least as large (then it would fail again: a tension keeps K indefinite for a whole
    // solve). Without constraints only a positive definite K + tau I is acceptable.
    if (llt_ && ((!llt_failed && try_llt_first(tau)) || (m == 0 && options.inertia_control))) {
      options.stop.throw_if_stopped();
      ++sol.factorizations;
      const FactorStatus st = llt_->factorize(k_values, tau);
      if (st == FactorStatus::failed) {
        sol.failure = "factorisation failed (non-finite Hessian or CHOLMOD error)";
        break;
      }
      if (st == FactorStatus::ok) {
        note_inertia(tau, true);
        const Schur sc = schur(*llt_, c, r_x, options.singular_tolerance);
        if (sc.singular) {  // dependent constraints: no shift of K helps
          sol.failure = "singular";
          break;
        }
        finish(sc, tau, 0, first_try);
        break;
      }
      note_inertia(tau, false);
      llt_failed = true;
      if (m == 0 && options.inertia_control) continue;
    }
    // K + tau I is not PD: the LDL^T's inertia tells whether the reduced Hessian is.
    SymmetricFactorization& f = ldlt();
    options.stop.throw_if_stopped();
    ++sol.factorizations;
    const FactorStatus st = f.factorize(k_values, tau, pattern_.size - embedded_);
    if (st == FactorStatus::failed) {
      sol.failure = "factorisation failed (non-finite Hessian or MUMPS error)";
      break;
    }
    note_inertia(tau, st == FactorStatus::ok && f.inertia().negative == 0);
    if (st != FactorStatus::ok) {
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
    const int reduced = f.inertia().negative - embedded_ - sc.negative;
    if (!options.inertia_control || reduced == 0) {
      finish(sc, tau, reduced, first_try);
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
  FactorStatus st = FactorStatus::not_positive_definite;
  if (try_llt_first(0.0)) {
    st = llt_->factorize(k_values, 0.0);
    if (st != FactorStatus::failed) note_inertia(0.0, st == FactorStatus::ok);
  }
  const bool use_llt = st == FactorStatus::ok;
  int negative_k = 0;
  if (st == FactorStatus::not_positive_definite) {
    st = ldlt().factorize(k_values, 0.0);
    negative_k = ldlt_->inertia().negative - embedded_;
    if (st != FactorStatus::failed) note_inertia(0.0, st == FactorStatus::ok && negative_k == 0);
  }
  auto solve_k = [&](const Eigen::MatrixXd& b) {
    return use_llt ? llt_->solve(b) : ldlt_->solve(b);
  };
  if (st != FactorStatus::ok) {
    out.failure = st == FactorStatus::failed
                      ? "factorisation failed (non-finite Hessian or factorisation error)"
                      : "singular";
  } else {
    const Schur sc = use_llt ? schur(*llt_, c, r_x, singular_tolerance)
                             : schur(*ldlt_, c, r_x, singular_tolerance);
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
      // Iterative refinement (two rounds at most): near a singular point the Schur
      // complement is ill-conditioned and the solves can lose digits; the residual of the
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
        apply(solve_k(ex), ec, cx, cl);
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
  if (try_llt_first(0.0)) {
    const FactorStatus st = llt_->factorize(k_values, 0.0);
    if (st != FactorStatus::failed) note_inertia(0.0, st == FactorStatus::ok);
    if (st == FactorStatus::ok) {
      out.hessian.positive = llt_->size();
      if (m == 0) {
        out.negative = 0;
        return out;
      }
      const Schur sc = schur(*llt_, c, Eigen::VectorXd::Zero(llt_->size()), singular_tolerance);
      if (!sc.singular) out.negative = 0;
      return out;
    }
  }
  SymmetricFactorization& f = ldlt();
  const FactorStatus st = f.factorize(k_values, 0.0);
  out.hessian = f.inertia();
  if (st != FactorStatus::failed) note_inertia(0.0, st == FactorStatus::ok && out.hessian.negative == 0);
  if (st != FactorStatus::ok) return out;
  if (m == 0) {
    out.negative = out.hessian.negative - embedded_;
    return out;
  }
  const Schur sc = schur(f, c, Eigen::VectorXd::Zero(f.size()), singular_tolerance);
  if (!sc.singular) out.negative = out.hessian.negative - embedded_ - sc.negative;
  return out;
}

}  // namespace memshell::solver
