#include "memshell/solver/reduced_basis.h"

#include <algorithm>
#include <cmath>

namespace memshell::solver {

ReducedBasis::ReducedBasis(const assembly::Assembler& assembler)
    : full_size_(assembler.free_dof_count()) {
  const int n_ctrl = assembler.control_count();
  column_of_.assign(n_ctrl, -1);
  dof_column_.assign(full_size_, -1);
  dof_coeff_.assign(full_size_, 0.0);
  dof_component_.assign(full_size_, -1);
  for (int c = 0; c < n_ctrl; ++c) {
    std::array<int, 3> dofs{-1, -1, -1};
    int mask = 0;
    for (int k = 0; k < 3; ++k) {
      const int f = assembler.free_index(3 * c + k);
      if (f < 0) continue;
      dofs[k] = f;
      mask |= 1 << k;
    }
    if (mask == 0) continue;
    const int j = static_cast<int>(control_.size());
    column_of_[c] = j;
    control_.push_back(c);
    mask_.push_back(mask);
    column_dofs_.push_back(dofs);
    for (int k = 0; k < 3; ++k)
      if (dofs[k] >= 0) {
        dof_column_[dofs[k]] = j;
        dof_component_[dofs[k]] = k;
      }
  }
  held_.assign(control_.size(), 1);

  // Reduced pattern: (column(a), column(b)) for every full entry (a, b), plus the diagonal.
  const assembly::SparsePattern& full = assembler.pattern();
  const int n = size();
  std::vector<std::vector<int>> rows(n);
  for (int j = 0; j < n; ++j) rows[j].push_back(j);
  for (int b = 0; b < full.size; ++b)
    for (int k = full.column_starts[b]; k < full.column_starts[b + 1]; ++k) {
      const int ja = dof_column_[full.row_indices[k]], jb = dof_column_[b];
      if (ja < 0 || jb < 0) continue;
      rows[std::max(ja, jb)].push_back(std::min(ja, jb));
    }
  pattern_.size = n;
  pattern_.column_starts.assign(1, 0);
  for (int j = 0; j < n; ++j) {
    std::sort(rows[j].begin(), rows[j].end());
    rows[j].erase(std::unique(rows[j].begin(), rows[j].end()), rows[j].end());
    pattern_.row_indices.insert(pattern_.row_indices.end(), rows[j].begin(), rows[j].end());
    pattern_.column_starts.push_back(static_cast<int>(pattern_.row_indices.size()));
  }
  diagonal_.resize(n);
  for (int j = 0; j < n; ++j) diagonal_[j] = pattern_.find(j, j);
  target_.assign(full.nonzeros(), -1);
  twice_.assign(full.nonzeros(), 0);
  full_rows_.resize(full.nonzeros());
  full_cols_.resize(full.nonzeros());
  for (int b = 0; b < full.size; ++b)
    for (int k = full.column_starts[b]; k < full.column_starts[b + 1]; ++k) {
      const int a = full.row_indices[k];
      full_rows_[k] = a;
      full_cols_[k] = b;
      const int ja = dof_column_[a], jb = dof_column_[b];
      if (ja < 0 || jb < 0) continue;
      target_[k] = pattern_.find(std::min(ja, jb), std::max(ja, jb));
      twice_[k] = ja == jb && a != b;
    }
}

void ReducedBasis::set_direction(int j, const Eigen::Vector3d& d) {
  held_[j] = 0;
  for (int k = 0; k < 3; ++k)
    if (column_dofs_[j][k] >= 0) dof_coeff_[column_dofs_[j][k]] = d[k];
}

void ReducedBasis::hold(int j) {
  held_[j] = 1;
  for (int k = 0; k < 3; ++k)
    if (column_dofs_[j][k] >= 0) dof_coeff_[column_dofs_[j][k]] = 0.0;
}

int ReducedBasis::held_count() const {
  return static_cast<int>(std::count(held_.begin(), held_.end(), 1));
}

void ReducedBasis::reduce(const Eigen::VectorXd& v, Eigen::VectorXd& out) const {
  out = Eigen::VectorXd::Zero(size());
  for (int f = 0; f < full_size_; ++f)
    if (dof_column_[f] >= 0) out[dof_column_[f]] += dof_coeff_[f] * v[f];
}

void ReducedBasis::reduce(const Eigen::MatrixXd& c, Eigen::MatrixXd& out) const {
  out = Eigen::MatrixXd::Zero(size(), c.cols());
  for (int f = 0; f < full_size_; ++f)
    if (dof_column_[f] >= 0) out.row(dof_column_[f]) += dof_coeff_[f] * c.row(f);
}

void ReducedBasis::expand(const Eigen::VectorXd& s, Eigen::VectorXd& out) const {
  out.resize(full_size_);
  for (int f = 0; f < full_size_; ++f)
    out[f] = dof_column_[f] >= 0 ? dof_coeff_[f] * s[dof_column_[f]] : 0.0;
}

void ReducedBasis::reduce_hessian(const Eigen::VectorXd& k_values, Eigen::VectorXd& out) const {
  out = Eigen::VectorXd::Zero(pattern_.nonzeros());
  // (N^T K N)_jl = sum over a in j, b in l of N_aj K_ab N_bl: each stored upper entry (a, b)
  // of K once, an off-diagonal pair inside one column twice (it stands for (a, b) and (b, a)).
  for (std::size_t k = 0; k < target_.size(); ++k) {
    if (target_[k] < 0) continue;
    const double w = dof_coeff_[full_rows_[k]] * dof_coeff_[full_cols_[k]];
    out[target_[k]] += (twice_[k] ? 2.0 : 1.0) * w * k_values[k];
  }
  double scale = 0.0;
  for (int j = 0; j < size(); ++j)
    if (!held_[j]) scale = std::max(scale, std::abs(out[diagonal_[j]]));
  if (scale == 0.0) scale = 1.0;
  for (int j = 0; j < size(); ++j)
    if (held_[j]) out[diagonal_[j]] = scale;
}

}  // namespace memshell::solver
