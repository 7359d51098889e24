#pragma once
// The sign count of a small symmetric matrix's eigenvalues (a Schur complement), with a
// relative zero test: what the inertia formulas neg(Z^T K Z) = neg(K) - neg(S) need.

#include <cmath>

#include <Eigen/Core>

namespace memshell::solver {

/// The number of negative eigenvalues; singular is set when one is within tol * max |e| of 0
/// or not finite (then the count does not apply).
inline int negative_eigenvalue_count(const Eigen::VectorXd& e, double tol, bool& singular) {
  singular = false;
  if (e.size() == 0) return 0;
  const double emax = e.cwiseAbs().maxCoeff();
  int neg = 0;
  for (Eigen::Index i = 0; i < e.size(); ++i) {
    if (!(std::abs(e[i]) > tol * emax) || !std::isfinite(e[i])) singular = true;
    else if (e[i] < 0) ++neg;
  }
  return neg;
}

}  // namespace memshell::solver
