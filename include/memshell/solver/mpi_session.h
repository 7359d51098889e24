#pragma once
// The process's MPI and PETSc, for a build with the PETSc backend (MEMSHELL_PETSC): the
// entry point of a process (the command line's main, a test program's main, the Python
// module) holds one MpiSession for its lifetime; nothing else initialises or finalises MPI.
// Without PETSc it does nothing and the process is rank 0 of 1.
//
// PETSc is initialised without the command line (memshell's flags are not PETSc's), with
// its signal handler off (SIGINT and SIGTERM are the command line's: cli/stop_signals.h),
// without reading .petscrc files or PETSC_OPTIONS, and its options database is emptied
// afterwards: the
// backend sets every solver parameter in code (petsc_ldlt.cpp), so no PETSC_OPTIONS of the
// environment changes a result. PETSc errors are returned, not printed, and become
// memshell::Error.

namespace memshell::solver {

class MpiSession {
 public:
  /// Initialises MPI (if not yet) and PETSc (if not yet).
  /// @throws Error  MPI or PETSc could not be initialised
  MpiSession();
  /// Finalises what the constructor initialised.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  /// This process's rank in the run and the number of processes (MPI_COMM_WORLD).
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// The processes of the run on this machine (this one included).
  int local_size() const { return local_size_; }
  /// Rank 0: the one process that writes files and prints progress.
  bool root() const { return rank_ == 0; }
  /// Ends every process of the run with this exit code (MPI_Abort; the processes may be
  /// waiting for each other). Returns only in a run of one process.
  void abort(int code) const;

 private:
  bool owns_mpi_ = false;
  bool owns_petsc_ = false;
  int rank_ = 0;
  int size_ = 1;
  int local_size_ = 1;
};

}  // namespace memshell::solver
