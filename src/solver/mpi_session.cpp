#include "memshell/solver/mpi_session.h"

#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "memshell/core/error.h"

#ifdef MEMSHELL_PETSC
#include <mpi.h>
#include <petscsys.h>
#endif

namespace memshell::solver {

#ifdef MEMSHELL_PETSC

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    // A process not started by mpirun is an MPI singleton, for which Open MPI would start a
    // daemon so that it could spawn processes; memshell never spawns, and the daemon cost
    // every command (and every test program) a fork and its start-up. The variable is left
    // as it is when set, and an mpirun launch (OMPI_COMM_WORLD_SIZE) is no singleton.
    if (!std::getenv("OMPI_COMM_WORLD_SIZE"))
      ::setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    // Serialized: the solve may run on another thread than main's, never two at once;
    // OpenMP threads of the assembly make no MPI calls.
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS)
      throw Error("MPI could not be initialised");
    owns_mpi_ = true;
  }
  PetscBool petsc = PETSC_FALSE;
  PetscInitialized(&petsc);
  if (!petsc) {
    // (PetscOptionsSetValue may be called before PetscInitialize.)
    PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
    PetscOptionsSetValue(nullptr, "-skip_petscrc", nullptr);
    // PetscInitialize reads the options of these variables (and acts on some, -info, at
    // once): hidden from it, put back for the process and its children. (At start-up, before
    // any thread of memshell's reads the environment.)
    std::vector<std::pair<std::string, std::string>> hidden;
    for (const char* name : {"PETSC_OPTIONS", "PETSC_OPTIONS_YAML"})
      if (const char* value = std::getenv(name)) {
        hidden.emplace_back(name, value);
        ::unsetenv(name);
      }
    const PetscErrorCode code = PetscInitializeNoArguments();
    for (const auto& [name, value] : hidden) ::setenv(name.c_str(), value.c_str(), 1);
    if (code != 0) throw Error("PETSc could not be initialised");
    owns_petsc_ = true;
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    PetscOptionsClear(nullptr);
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &local_size_);
  MPI_Comm_free(&node);
}

MpiSession::~MpiSession() {
  if (owns_petsc_) PetscFinalize();
  if (owns_mpi_) MPI_Finalize();
}

void MpiSession::abort(int code) const {
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
}

#else

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
void MpiSession::abort(int) const {}

#endif

}  // namespace memshell::solver
