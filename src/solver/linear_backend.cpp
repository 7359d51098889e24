#include "memshell/solver/linear_backend.h"

#include "memshell/core/error.h"
#include "memshell/solver/petsc_ldlt.h"
#include "memshell/solver/sparse_ldlt.h"

namespace memshell::solver {

const char* to_string(LinearBackend b) {
  switch (b) {
    case LinearBackend::serial: return "serial";
    case LinearBackend::petsc: return "petsc";
  }
  return "?";
}

bool petsc_available() {
#ifdef MEMSHELL_PETSC
  return true;
#else
  return false;
#endif
}

std::unique_ptr<SymmetricFactorization> make_ldlt(const assembly::SparsePattern& pattern,
                                                  LinearBackend backend,
                                                  const std::vector<int>& order) {
  if (backend == LinearBackend::petsc) {
    if (!petsc_available())
      throw Error("this build has no PETSc backend (configure with MEMSHELL_PETSC=ON)");
    return std::make_unique<PetscLdlt>(pattern);
  }
  return std::make_unique<SparseLdlt>(pattern, order);
}

}  // namespace memshell::solver
