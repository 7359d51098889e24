// Smallest eigenpairs of the constrained Hessian by shift-invert Lanczos (eigen_analysis.h).
#include "memshell/solver/eigen_analysis.h"

#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

#include <Eigen/Dense>

#include "memshell/solver/eigenvalue_signs.h"

#include "memshell/assembly/assembler.h"
#include "memshell/solver/sparse_cholesky.h"

namespace memshell::solver {

namespace {

/// y = K x for K given by its upper triangle.
Eigen::VectorXd symmetric_product(const assembly::SparsePattern& p, const Eigen::VectorXd& v,
                                  const Eigen::VectorXd& x) {
  Eigen::VectorXd y = Eigen::VectorXd::Zero(p.size);
  for (int j = 0; j < p.size; ++j)
    for (int k = p.column_starts[j]; k < p.column_starts[j + 1]; ++k) {
      const int i = p.row_indices[k];
      y[i] += v[k] * x[j];
      if (i != j) y[j] += v[k] * x[i];
    }
  return y;
}

/// The bordered solve x -> y of the header comment for A = K - sigma I, factorised in f.
/// Spectra's operator interface (Scalar, rows, cols, set_shift, perform_op).
class BorderedShiftSolve {
 public:
  using Scalar = double;
  BorderedShiftSolve(const SparseCholesky& f, const Eigen::MatrixXd& c, StopToken stop)
      : f_(f), stop_(stop) {
    if (c.cols() == 0) return;
    y_ = f.solve(c);                       // A^{-1} C
    const Eigen::MatrixXd s = c.transpose() * y_;  // S = C^T A^{-1} C
    s_eig_.compute(0.5 * (s + s.transpose()));
    c_ = c;
  }
  /// neg(S) and whether S is (numerically) singular.
  int schur_negative(bool& singular, double tol = 1e-12) const {
    singular = false;
    return c_.cols() == 0 ? 0 : negative_eigenvalue_count(s_eig_.eigenvalues(), tol, singular);
  }
  Eigen::Index rows() const { return f_.size(); }
  Eigen::Index cols() const { return f_.size(); }
  void set_shift(double) {}  // sigma is in the factorisation already
  void perform_op(const double* x_in, double* y_out) const {
    // (Spectra's restarts are internal to compute(): a stop is read per operation, which
    // costs one atomic load against two triangular solves.)
    stop_.throw_if_stopped();
    ++operations_;
    const Eigen::Map<const Eigen::VectorXd> x(x_in, rows());
    Eigen::Map<Eigen::VectorXd> y(y_out, rows());
    const Eigen::VectorXd ax = f_.solve(x);  // A^{-1} x
    if (c_.cols() == 0) {
      y = ax;
      return;
    }
    // z = S^{-1} C^T A^{-1} x, y = A^{-1} x - A^{-1} C z (C^T y = 0 by construction).
    const Eigen::VectorXd q = s_eig_.eigenvectors().transpose() * (c_.transpose() * ax);
    const Eigen::VectorXd z =
        s_eig_.eigenvectors() * q.cwiseQuotient(s_eig_.eigenvalues());
    y = ax - y_ * z;
  }
  int operations() const { return operations_; }

 private:
  const SparseCholesky& f_;
  StopToken stop_;
  Eigen::MatrixXd c_, y_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> s_eig_;
  mutable int operations_ = 0;
};

/// The analysis on a matrix whose every dof is active.
EigenResult eigenpairs_on(const assembly::SparsePattern& pattern, const Eigen::VectorXd& k_values,
                          const Eigen::MatrixXd& c, const EigenOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  EigenResult out;
  const int n = pattern.size;
  const int m = static_cast<int>(c.cols());
  auto finish = [&](std::string failure) {
    out.failure = std::move(failure);
    out.ok = out.failure.empty();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const int nev = std::min(options.count, n - m - 1);
  if (nev < 1) return finish("too few free dofs for an eigenvalue count of " +
                             std::to_string(options.count));

  // Orthonormal basis Q of span(C): the projector P = I - Q Q^T onto T.
  Eigen::MatrixXd q;
  if (m > 0) q = Eigen::HouseholderQR<Eigen::MatrixXd>(c).householderQ() * Eigen::MatrixXd::Identity(n, m);
  auto project = [&](Eigen::Ref<Eigen::VectorXd> v) {
    if (m > 0) v -= q * (q.transpose() * v);
  };

  // Shift search: sigma below every eigenvalue of Z^T K Z (count below sigma = 0).
  const double scale =
      std::max(1e-300, k_values.size() > 0 ? k_values.cwiseAbs().maxCoeff() : 0.0);
  double tau = options.initial_shift * scale;  // tau = -sigma
  SparseCholesky llt(pattern, FactorMethod::supernodal_llt);
  std::unique_ptr<SparseCholesky> ldlt;
  const SparseCholesky* f = nullptr;
  std::unique_ptr<BorderedShiftSolve> op;
  for (int attempt = 0; attempt < options.max_shift_attempts; ++attempt, tau *= options.shift_growth) {
    options.stop.throw_if_stopped();
    ++out.factorizations;
    int below = 0;
    const FactorStatus st = llt.factorize(k_values, tau);
    if (st == FactorStatus::failed) return finish("factorisation failed (non-finite Hessian)");
    if (st == FactorStatus::ok) {
      f = &llt;  // K - sigma I PD: S PD, nothing below sigma
    } else {
      if (!ldlt) ldlt = std::make_unique<SparseCholesky>(pattern, FactorMethod::simplicial_ldlt);
      ++out.factorizations;
      if (ldlt->factorize(k_values, tau) != FactorStatus::ok) continue;  // zero pivot: move on
      f = ldlt.get();
      below = ldlt->inertia().negative;
    }
    op = std::make_unique<BorderedShiftSolve>(*f, c, options.stop);
    bool singular = false;
    below -= op->schur_negative(singular);
    if (singular) {
      if (f == &llt) return finish("singular (dependent constraint gradients)");
      continue;
    }
    if (below == 0) break;
    op.reset();
  }
  if (!op) return finish("no shift below the smallest eigenvalue found");
  out.shift = -tau;

  const int ncv = std::min(n - m, std::max(options.krylov_dimension > 0 ? options.krylov_dimension
                                                                        : 2 * nev + 1,
                                           std::max(nev + 1, 20)));
  Spectra::SymEigsShiftSolver<BorderedShiftSolve> eigs(*op, nev, std::max(ncv, nev + 1), -tau);
  // Start in T (so the Krylov space stays there) from a reproducible random vector.
  std::mt19937 gen(options.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd v0(n);
  for (int i = 0; i < n; ++i) v0[i] = uni(gen);
  project(v0);
  eigs.init(v0.data());
  eigs.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.tolerance,
               Spectra::SortRule::SmallestAlge);
  out.operations = op->operations();
  if (eigs.info() != Spectra::CompInfo::Successful) return finish("not converged");

  Eigen::VectorXd values = eigs.eigenvalues();
  Eigen::MatrixXd vectors = eigs.eigenvectors();
  std::vector<int> order(static_cast<std::size_t>(values.size()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  out.values.resize(nev);
  out.vectors.resize(n, nev);
  out.multipliers.resize(m, nev);
  for (int j = 0; j < nev; ++j) {
    Eigen::VectorXd phi = vectors.col(order[j]);
    project(phi);  // round-off only: the Krylov space is in T
    phi.normalize();
    // Sign convention: the largest component positive (modes are defined up to sign).
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] < 0) phi = -phi;
    out.values[j] = values[order[j]];
    out.vectors.col(j) = phi;
    // nu = -(C^T C)^{-1} C^T K phi from (1) (C^T phi = 0).
    if (m > 0)
      out.multipliers.col(j) =
          -(c.transpose() * c).ldlt().solve(c.transpose() * symmetric_product(pattern, k_values, phi));
  }
  return finish("");
}

}  // namespace

EigenResult smallest_eigenpairs(const assembly::SparsePattern& pattern,
                                const Eigen::VectorXd& k_values, const Eigen::MatrixXd& c,
                                const EigenOptions& options) {
  // Active dofs: a nonzero in their row of K or of C.
  const int n = pattern.size;
  std::vector<char> active(static_cast<std::size_t>(n), 0);
  for (int j = 0; j < n; ++j)
    for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k)
      if (k_values[k] != 0.0) active[pattern.row_indices[k]] = active[j] = 1;
  for (int i = 0; i < n; ++i)
    if (c.cols() > 0 && (c.row(i).array() != 0.0).any()) active[i] = 1;
  std::vector<int> index(static_cast<std::size_t>(n), -1), dofs;
  for (int i = 0; i < n; ++i)
    if (active[i]) {
      index[i] = static_cast<int>(dofs.size());
      dofs.push_back(i);
    }
  const int n_active = static_cast<int>(dofs.size());
  if (n_active == n) return eigenpairs_on(pattern, k_values, c, options);

  // The submatrix of the active dofs (same upper-triangular CSC layout).
  assembly::SparsePattern sub;
  sub.size = n_active;
  sub.column_starts.push_back(0);
  std::vector<double> values;
  for (int j : dofs) {
    for (int k = pattern.column_starts[j]; k < pattern.column_starts[j + 1]; ++k)
      if (index[pattern.row_indices[k]] >= 0) {
        sub.row_indices.push_back(index[pattern.row_indices[k]]);
        values.push_back(k_values[k]);
      }
    sub.column_starts.push_back(static_cast<int>(sub.row_indices.size()));
  }
  Eigen::MatrixXd c_sub(n_active, c.cols());
  for (int a = 0; a < n_active; ++a) c_sub.row(a) = c.row(dofs[a]);
  EigenResult r = eigenpairs_on(
      sub, Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size())),
      c_sub, options);
  r.inactive_dofs = n - n_active;
  if (r.ok) {
    Eigen::MatrixXd full = Eigen::MatrixXd::Zero(n, r.vectors.cols());
    for (int a = 0; a < n_active; ++a) full.row(dofs[a]) = r.vectors.row(a);
    r.vectors = std::move(full);
  }
  return r;
}

Eigen::MatrixX3d mode_displacement(const assembly::Assembler& assembler,
                                   const Eigen::Ref<const Eigen::VectorXd>& free_mode) {
  Eigen::MatrixX3d u = Eigen::MatrixX3d::Zero(assembler.control_count(), 3);
  assembler.add_to_free(free_mode, 1.0, u);
  return u;
}

}  // namespace memshell::solver
