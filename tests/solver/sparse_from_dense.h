#pragma once
// Test helper: the upper-triangular CSC pattern and values of a dense symmetric matrix
// (entries != 0 and the whole diagonal), the layout SparseCholesky and the eigen analysis read.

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

}  // namespace memshell::solver::testing
