// The main of every test program in a build with the PETSc backend: MPI and PETSc live for
// the program's lifetime (solver/mpi_session.h), as the command line's main holds them.
// The serial LDL^T of such a build is MPI's MUMPS on MPI_COMM_SELF and needs them too.
#include <gtest/gtest.h>

#include "memshell/solver/mpi_session.h"

int main(int argc, char** argv) {
  const memshell::solver::MpiSession mpi;
  ::testing::InitGoogleTest(&argc, argv);
  // Several processes (mpirun -n 2): rank 0 reports, the others only run.
  if (!mpi.root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  return RUN_ALL_TESTS();
}
