#pragma once
// Symmetric indefinite sparse factorisation with inertia (MUMPS, sequential, SYM = 2):
// P (K + shift I) P^T = L D L^T with threshold pivoting (1x1 and 2x2 pivots), so unlike a
// simplicial LDL^T without pivoting it does not break down on a nonsingular indefinite K,
// and its multifrontal dense kernels are fast. The inertia follows from Sylvester's law of
// inertia: the number of negative eigenvalues of K + shift I is the number of negative
// pivots of D (INFOG(12)); pivots found null by MUMPS's null-pivot detection (ICNTL(24),
// threshold relative to ||K||) are counted as zero eigenvalues.
//
// The pattern (upper-triangular CSC from assembly) is analysed once in the constructor
// (ordering, elimination tree); every factorize() reuses that analysis. Failures are
// reported through status() (SparseCholesky's habit), never thrown, except that a failed
// analysis (out of memory) throws.
//
// A build with the PETSc backend links the MPI build of MUMPS (the sequential one defines the
// same symbols): this factorisation then runs on MPI_COMM_SELF and needs MPI initialised
// (mpi_session.h), else it throws.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/solver/sparse_cholesky.h"
#include "memshell/solver/symmetric_factorization.h"

namespace memshell::solver {

class SparseLdlt final : public SymmetricFactorization {
 public:
  /// Symbolic analysis of the pattern (values are not needed).
  /// @param[in] pattern  upper-triangular CSC pattern; must outlive this object
  /// @param[in] order    optional pivot order: order[i] = position of unknown i (0-based);
  ///                     empty = MUMPS's own choice
  explicit SparseLdlt(const assembly::SparsePattern& pattern, const std::vector<int>& order = {});
  ~SparseLdlt() override;
  SparseLdlt(const SparseLdlt&) = delete;
  SparseLdlt& operator=(const SparseLdlt&) = delete;

  int size() const override { return pattern_.size; }

  /// Numeric factorisation of K + shift I. ok: nonsingular (inertia().zero == 0);
  /// singular: a pivot was null (inertia() still counts the signs); failed: non-finite
  /// values or a MUMPS error.
  /// @param[in] values  nnz values in pattern order
  /// @param[in] shift   diagonal shift tau (pN/nm)
  /// @param[in] shifted_count  the shift goes on the first shifted_count diagonal entries
  ///                           only (-1: all), not on the zero block of a bordered matrix
  FactorStatus factorize(const Eigen::Ref<const Eigen::VectorXd>& values, double shift = 0.0,
                         int shifted_count = -1) override;
  FactorStatus status() const override { return status_; }
  double shift() const { return shift_; }

  /// Inertia of K + shift I of the last factorisation (status ok or singular).
  Inertia inertia() const override { return inertia_; }

  /// Solve (K + shift I) X = B for one or more right-hand sides (n x k).
  /// Requires status() == ok.
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const override;

 private:
  struct Impl;
  const assembly::SparsePattern& pattern_;
  std::unique_ptr<Impl> impl_;
  FactorStatus status_ = FactorStatus::failed;
  Inertia inertia_;
  double shift_ = 0.0;
};

}  // namespace memshell::solver
