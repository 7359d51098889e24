#pragma once
// A sparse basis N (n_free x n_columns) of a subspace of the free dofs, one column per
// control point, for Newton solves restricted to u = u0 + N s (docs/solver.md "Normal-only
// updates on closed surfaces"). Column j spans the free components of control point c_j along a
// direction d_j (3-vector, xyz): N[free_index(3 c_j + k), j] = d_j[k] for the free k. The
// direction is set per Newton solve (set_direction; e.g. the unit normal), and a column can
// be held (hold: d_j = 0, s_j stays 0), so the sparsity pattern of the reduced Hessian
//     K_r = N^T K N      (n_columns x n_columns, upper CSC)
// is built once per mesh from the full pattern (columns j, l couple where any dof of c_j
// meets one of c_l in K, i.e. control points sharing an element) and only its values are
// refilled. A held column gets the identity row/column scaled by the largest free diagonal
// (K_r stays nonsingular with the pattern unchanged, and the step s_j is 0 because its
// residual entry is 0).
//
// Reduction of the Newton pieces (exact, N is constant within a solve):
//     gradient  g_r = N^T g,   constraint gradients C_r = N^T C,   Hessian K_r = N^T K N,
// and a reduced step ds maps back to du = N ds.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/assembler.h"
#include "memshell/assembly/sparse_pattern.h"

namespace memshell::solver {

class ReducedBasis {
 public:
  /// One column per control point with at least one free dof (ascending control id).
  /// All columns start held (d = 0); set_direction makes them active.
  /// @param[in] assembler  free-dof numbering and the full Hessian pattern
  explicit ReducedBasis(const assembly::Assembler& assembler);

  int size() const { return static_cast<int>(control_.size()); }
  int full_size() const { return full_size_; }
  /// Control point of column j.
  int control(int j) const { return control_[j]; }
  /// Column of control point c, or -1 (no free dof).
  int column_of(int c) const { return column_of_[c]; }
  /// Free components of column j's control point (bit k set: component k free).
  int free_mask(int j) const { return mask_[j]; }
  const assembly::SparsePattern& pattern() const { return pattern_; }

  /// Column j moves along d (xyz; only the free components are used, not renormalised).
  void set_direction(int j, const Eigen::Vector3d& d);
  /// Column j does not move in this solve (s_j = 0).
  void hold(int j);
  bool held(int j) const { return held_[j] != 0; }
  int held_count() const;

  /// out = N^T v (n_columns), 0 at held columns.
  /// @param[in] v  n_free vector (e.g. a force, pN)
  void reduce(const Eigen::VectorXd& v, Eigen::VectorXd& out) const;
  /// out = N^T C (n_columns x m).
  void reduce(const Eigen::MatrixXd& c, Eigen::MatrixXd& out) const;
  /// out = N s (n_free): the free-dof displacement of reduced coordinates s (nm).
  void expand(const Eigen::VectorXd& s, Eigen::VectorXd& out) const;
  /// Values of K_r = N^T K N in pattern() order, held columns as scaled identity.
  /// @param[in] k_values  nnz values of the full free Hessian (Assembler pattern order)
  void reduce_hessian(const Eigen::VectorXd& k_values, Eigen::VectorXd& out) const;

 private:
  int full_size_ = 0;
  std::vector<int> control_, column_of_, mask_;
  std::vector<char> held_;
  // Per free dof: its column (-1 none) and its coefficient in that column.
  std::vector<int> dof_column_;
  std::vector<double> dof_coeff_;
  std::vector<int> dof_component_;
  // Per column: up to 3 free dofs (-1 unused).
  std::vector<std::array<int, 3>> column_dofs_;
  // Per full nnz k: reduced nnz index (-1 none) and whether the entry is an off-diagonal
  // pair inside one column (counted twice: K is stored as its upper triangle).
  std::vector<int> target_;
  std::vector<char> twice_;
  std::vector<int> full_rows_, full_cols_;
  std::vector<int> diagonal_;  // reduced nnz index of (j, j)
  assembly::SparsePattern pattern_;
};

}  // namespace memshell::solver
