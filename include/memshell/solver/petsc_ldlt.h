#pragma once
// Symmetric indefinite factorisation with inertia over the processes of an MPI run: MUMPS's
// LDL^T (SYM = 2, 1x1 and 2x2 pivots) through PETSc, the matrix distributed by contiguous
// blocks of rows (MPISBAIJ, the upper triangle, preallocated exactly from the pattern).
// The same contract as SparseLdlt (symmetric_factorization.h): the inertia of K + shift I
// from MatGetInertia (INFOG(12) negative pivots, INFOG(28) null pivots under MUMPS's
// null-pivot detection at the same threshold as SparseLdlt), the analysis done once here and
// reused by every factorize().
//
// Every process of the run calls every method with the same arguments (collective): each
// holds the whole assembled matrix today and loads only its own rows; solve() returns the
// whole solution on every process, so the processes stay in step. Needs a build with
// MEMSHELL_PETSC and an MpiSession (mpi_session.h); otherwise the constructor throws.

#include <memory>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/solver/symmetric_factorization.h"

namespace memshell::solver {

/// MUMPS's statistics of the last factorisation (over all processes).
struct FactorStatistics {
  double entries = 0.0;       ///< entries in the factors, INFOG(29)
  double flops = 0.0;         ///< floating-point operations of the elimination, RINFOG(3)
  double peak_mb_max = 0.0;  ///< memory of the factorisation (10^6 bytes), largest process, INFOG(21)
  double peak_mb_total = 0.0;  ///< the same summed over the processes, INFOG(22)
};

class PetscLdlt final : public SymmetricFactorization {
 public:
  /// The distributed matrix, its preallocation and MUMPS's analysis of the pattern.
  /// @param[in] pattern  upper-triangular CSC pattern; must outlive this object
  /// @throws Error  no PETSc in this build or no MpiSession, or a PETSc error
  explicit PetscLdlt(const assembly::SparsePattern& pattern);
  ~PetscLdlt() override;
  PetscLdlt(const PetscLdlt&) = delete;
  PetscLdlt& operator=(const PetscLdlt&) = delete;

  int size() const override { return pattern_.size; }
  FactorStatus factorize(const Eigen::Ref<const Eigen::VectorXd>& values, double shift = 0.0,
                         int shifted_count = -1) override;
  FactorStatus status() const override { return status_; }
  Inertia inertia() const override { return inertia_; }
  Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const override;

  /// Statistics of the last factorisation (status ok or singular).
  FactorStatistics statistics() const;

  /// The rows [first, last) this process owns.
  int first_row() const;
  int last_row() const;

 private:
  struct Impl;
  const assembly::SparsePattern& pattern_;
  std::unique_ptr<Impl> impl_;
  FactorStatus status_ = FactorStatus::failed;
  Inertia inertia_;
};

}  // namespace memshell::solver
