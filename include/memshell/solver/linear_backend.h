#pragma once
// Where the Newton step's sparse factorisations run (docs/parallel.md):
//  - serial: CHOLMOD's supernodal LL^T where K + tau I is positive definite, MUMPS's LDL^T
//    in this process otherwise (kkt_solver.h);
//  - petsc:  MUMPS's LDL^T through PETSc, distributed over the processes of the MPI run
//    (petsc_ldlt.h), for every factorisation of the Newton step and its inertia. Needs a
//    build with MEMSHELL_PETSC and an MpiSession (mpi_session.h).

#include <memory>
#include <string>
#include <vector>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/solver/symmetric_factorization.h"

namespace memshell::solver {

enum class LinearBackend { serial, petsc };
const char* to_string(LinearBackend b);

/// Whether this build has the PETSc backend (CMake option MEMSHELL_PETSC).
bool petsc_available();

/// The LDL^T with inertia of a backend: SparseLdlt (serial; order as SparseLdlt takes it)
/// or PetscLdlt (petsc; its own ordering, order is not used).
/// @throws Error  petsc in a build without it
std::unique_ptr<SymmetricFactorization> make_ldlt(const assembly::SparsePattern& pattern,
                                                  LinearBackend backend,
                                                  const std::vector<int>& order = {});

}  // namespace memshell::solver
