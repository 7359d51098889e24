#pragma once
// CHOLMOD wrapper for the symmetric free-dof Hessian K (upper-triangular CSC pattern
// from assembly). The symbolic analysis (fill-reducing ordering, elimination tree,
// supernodes) is done once in the constructor and reused for every numeric
// factorisation of a matrix with the same pattern.
//
// Two methods:
//  - supernodal LL^T (BLAS-3, the fast path): succeeds only if K + shift I is positive
//    definite; otherwise status() is not_positive_definite and minor() names the column;
//  - simplicial LDL^T without pivoting: factors symmetric indefinite matrices as long as
//    no pivot is (numerically) zero, and gives the inertia of K + shift I by Sylvester's
//    law of inertia (P K P^T = L D L^T is a congruence; the signs of D are the signs of
//    the eigenvalues of K). Without pivoting it can break down (zero pivot) even for a
//    nonsingular K, and it is less stable than Bunch–Kaufman; we report that as singular.
// Factorisations report through status() rather than throwing (Eigen's info() habit).
// Index type: CHOLMOD's int interface (nnz(L) < 2^31).

#include <memory>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"

namespace memshell::solver {

enum class FactorMethod { supernodal_llt, simplicial_ldlt };
enum class FactorStatus { ok, not_positive_definite, singular, failed };
const char* to_string(FactorStatus s);

/// Eigenvalue sign counts of a symmetric matrix.
struct Inertia {
  int negative = 0;
  int zero = 0;
  int positive = 0;
};

class SparseCholesky {
 public:
  /// Symbolic analysis of the pattern (values are not needed).
  /// @param[in] pattern  upper-triangular CSC pattern; must outlive this object
  SparseCholesky(const assembly::SparsePattern& pattern, FactorMethod method);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  FactorMethod method() const { return method_; }
  int size() const { return pattern_.size; }

  /// Numeric factorisation of K + shift I.
  /// @param[in] values  nnz values in pattern order (copied into CHOLMOD's matrix)
  /// @param[in] shift   diagonal shift tau >= 0 (pN/nm), done by CHOLMOD (beta I + A)
  FactorStatus factorize(const Eigen::Ref<const Eigen::VectorXd>& values, double shift = 0.0);
  FactorStatus status() const { return status_; }
  /// First column where LL^T failed (size() if it did not).
  int minor() const { return minor_; }
  /// The shift of the last factorisation.
  double shift() const { return shift_; }

  /// Solve (K + shift I) X = B for one or more right-hand sides (n x k).
  /// Requires status() == ok.
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const;

  /// Inertia of K + shift I from the signs of D (LDL^T only; for LL^T with status ok it
  /// is (0, 0, n)). A pivot with |d| <= zero_tolerance * max|d| counts as zero.
  Inertia inertia(double zero_tolerance = 1e-13) const;

 private:
  struct Impl;
  const assembly::SparsePattern& pattern_;
  FactorMethod method_;
  std::unique_ptr<Impl> impl_;
  FactorStatus status_ = FactorStatus::failed;
  int minor_ = 0;
  double shift_ = 0.0;
};

}  // namespace memshell::solver
