#include "memshell/solver/bordered_eigen_analysis.h"

#include <Spectra/SymEigsShiftSolver.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "memshell/solver/eigenvalue_signs.h"

#include "memshell/solver/sparse_ldlt.h"

namespace memshell::solver {

namespace {

/// The operator of the header comment, for Spectra (Scalar, rows, cols, set_shift, perform_op).
class BorderedOperator {
 public:
  using Scalar = double;
  BorderedOperator(const SparseLdlt& f, int n, const Eigen::MatrixXd& c, StopToken stop)
      : f_(f), n_(n), stop_(stop) {
    if (c.cols() == 0) return;
    Eigen::MatrixXd c_ext = Eigen::MatrixXd::Zero(f.size(), c.cols());
    c_ext.topRows(n) = c;
    y_ = f.solve(c_ext);                                // A^{-1} [C; 0]
    const Eigen::MatrixXd s = c.transpose() * y_.topRows(n);
    s_eig_.compute(0.5 * (s + s.transpose()));
    c_ = c;
  }
  int schur_negative(bool& singular, double tol = 1e-12) const {
    singular = false;
    return c_.cols() == 0 ? 0 : negative_eigenvalue_count(s_eig_.eigenvalues(), tol, singular);
  }
  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  void set_shift(double) {}  // sigma is in the factorisation
  void perform_op(const double* x_in, double* y_out) const {
    stop_.throw_if_stopped();
    ++operations_;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(f_.size());
    rhs.head(n_) = Eigen::Map<const Eigen::VectorXd>(x_in, n_);
    Eigen::VectorXd a = f_.solve(rhs);
    if (c_.cols() > 0) {
      const Eigen::VectorXd q = s_eig_.eigenvectors().transpose() * (c_.transpose() * a.head(n_));
      a -= y_ * (s_eig_.eigenvectors() * q.cwiseQuotient(s_eig_.eigenvalues()));
    }
    Eigen::Map<Eigen::VectorXd>(y_out, n_) = a.head(n_);
  }
  int operations() const { return operations_; }

 private:
  const SparseLdlt& f_;
  int n_;
  StopToken stop_;
  Eigen::MatrixXd c_, y_;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> s_eig_;
  mutable int operations_ = 0;
};

}  // namespace

EigenResult smallest_bordered_eigenpairs(const assembly::SparsePattern& bordered,
                                         const Eigen::VectorXd& values, int embedded,
                                         const Eigen::MatrixXd& c, const std::vector<int>& order,
                                         const EigenOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  EigenResult out;
  const int n = bordered.size - embedded;
  const int m = static_cast<int>(c.cols());
  auto finish = [&](std::string failure) {
    out.failure = std::move(failure);
    out.ok = out.failure.empty();
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  const int dim = n - embedded - m;  // dim T for J and C of full rank
  const int nev = std::min(options.count, dim - 1);
  if (nev < 1) return finish("too few free dofs for an eigenvalue count of " +
                             std::to_string(options.count));
  const double scale = std::max(1e-300, values.size() > 0 ? values.cwiseAbs().maxCoeff() : 0.0);
  double tau = options.initial_shift * scale;  // tau = -sigma
  SparseLdlt f(bordered, order);
  std::unique_ptr<BorderedOperator> op;
  for (int attempt = 0; attempt < options.max_shift_attempts; ++attempt, tau *= options.shift_growth) {
    options.stop.throw_if_stopped();
    ++out.factorizations;
    const FactorStatus st = f.factorize(values, tau, n);
    if (st == FactorStatus::failed) return finish("factorisation failed (non-finite Hessian)");
    if (st != FactorStatus::ok) continue;  // a null pivot at this shift: move on
    op = std::make_unique<BorderedOperator>(f, n, c, options.stop);
    bool singular = false;
    const int below = f.inertia().negative - embedded - op->schur_negative(singular);
    if (!singular && below == 0) break;
    op.reset();
  }
  if (!op) return finish("no shift below the smallest eigenvalue found");
  out.shift = -tau;

  const int ncv = std::min(dim, std::max(options.krylov_dimension > 0 ? options.krylov_dimension
                                                                      : 2 * nev + 1,
                                         std::max(nev + 1, 20)));
  Spectra::SymEigsShiftSolver<BorderedOperator> eigs(*op, nev, std::max(ncv, nev + 1), -tau);
  std::mt19937 gen(options.seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Eigen::VectorXd v(n), v0(n);
  for (int i = 0; i < n; ++i) v[i] = uni(gen);
  op->perform_op(v.data(), v0.data());  // into T
  eigs.init(v0.data());
  eigs.compute(Spectra::SortRule::LargestMagn, options.max_restarts, options.tolerance,
               Spectra::SortRule::SmallestAlge);
  out.operations = op->operations();
  if (eigs.info() != Spectra::CompInfo::Successful) return finish("not converged");
  const Eigen::VectorXd vals = eigs.eigenvalues();
  const Eigen::MatrixXd vecs = eigs.eigenvectors();
  std::vector<int> idx(static_cast<std::size_t>(vals.size()));
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return vals[a] < vals[b]; });
  out.values.resize(nev);
  out.vectors.resize(n, nev);
  out.multipliers = Eigen::MatrixXd::Zero(m, nev);
  for (int j = 0; j < nev; ++j) {
    Eigen::VectorXd phi = vecs.col(idx[j]).normalized();
    Eigen::Index imax = 0;
    phi.cwiseAbs().maxCoeff(&imax);
    if (phi[imax] < 0) phi = -phi;  // modes are defined up to sign: largest entry positive
    out.values[j] = vals[idx[j]];
    out.vectors.col(j) = phi;
  }
  return finish("");
}

}  // namespace memshell::solver
