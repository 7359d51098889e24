#pragma once
// Test matrices of the solver tests: the upper-triangular CSC pattern and values of a dense
// symmetric matrix (the layout SparseCholesky and the eigen analysis read), and the shifted
// 1D Laplacian with its exact spectrum.

#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"

namespace memshell::solver::testing {

inline void to_sparse(const Eigen::MatrixXd& a, assembly::SparsePattern& p, Eigen::VectorXd& v) {
  const int n = static_cast<int>(a.rows());
  p = assembly::SparsePattern{};
  p.size = n;
  p.column_starts.push_back(0);
  std::vector<double> vals;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i <= j; ++i)
      if (a(i, j) != 0.0 || i == j) {
        p.row_indices.push_back(i);
        vals.push_back(a(i, j));
      }
    p.column_starts.push_back(static_cast<int>(p.row_indices.size()));
  }
  v = Eigen::Map<Eigen::VectorXd>(vals.data(), static_cast<int>(vals.size()));
}

/// tridiag(-1, 2, -1) - sigma I, eigenvalues 2 - 2 cos(k pi / (n + 1)) - sigma.
inline Eigen::MatrixXd shifted_laplacian(int n, double sigma) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = 2.0 - sigma;
    if (i + 1 < n) a(i, i + 1) = a(i + 1, i) = -1.0;
  }
  return a;
}

}  // namespace memshell::solver::testing
