#pragma once
// A symmetric indefinite factorisation with inertia, as the KKT solver uses it: factorise
// K + shift I (the shift on the leading diagonal entries only), read the inertia, solve.
// Two implementations: SparseLdlt (MUMPS in this process) and PetscLdlt (MUMPS through
// PETSc over the processes of the run, petsc_ldlt.h). linear_backend.h chooses.

#include <Eigen/Core>

#include "memshell/solver/sparse_cholesky.h"

namespace memshell::solver {

class SymmetricFactorization {
 public:
  virtual ~SymmetricFactorization() = default;
  virtual int size() const = 0;
  /// Numeric factorisation of K + shift I. ok: nonsingular (inertia().zero == 0);
  /// singular: a pivot was null (inertia() still counts the signs); failed: non-finite
  /// values or a factorisation error.
  /// @param[in] values  nnz values in pattern order
  /// @param[in] shift   diagonal shift tau (pN/nm)
  /// @param[in] shifted_count  the shift goes on the first shifted_count diagonal entries
  ///                           only (-1: all), not on the zero block of a bordered matrix
  virtual FactorStatus factorize(const Eigen::Ref<const Eigen::VectorXd>& values,
                                 double shift = 0.0, int shifted_count = -1) = 0;
  virtual FactorStatus status() const = 0;
  /// Inertia of K + shift I of the last factorisation (status ok or singular).
  virtual Inertia inertia() const = 0;
  /// Solve (K + shift I) X = B for one or more right-hand sides (n x k). Requires
  /// status() == ok. Every process of the run gets the whole of X.
  virtual Eigen::MatrixXd solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const = 0;
};

}  // namespace memshell::solver
