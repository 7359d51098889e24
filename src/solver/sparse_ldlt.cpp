#include "memshell/solver/sparse_ldlt.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <dmumps_c.h>
#ifdef MEMSHELL_MUMPS_MPI
#include <mpi.h>
#endif

#include "memshell/core/error.h"

namespace memshell::solver {

namespace {

// MUMPS's control arrays are documented 1-based (ICNTL(7) is icntl[6]).
int& icntl(DMUMPS_STRUC_C& id, int k) { return id.icntl[k - 1]; }
double& cntl(DMUMPS_STRUC_C& id, int k) { return id.cntl[k - 1]; }
int info(const DMUMPS_STRUC_C& id, int k) { return id.info[k - 1]; }
int infog(const DMUMPS_STRUC_C& id, int k) { return id.infog[k - 1]; }

#ifdef MEMSHELL_MUMPS_MPI
/// The MPI build of MUMPS (a build with the PETSc backend): this process alone.
int self_communicator() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised)
    throw Error("the LDL^T factorisation of this build needs MPI: an MpiSession "
                "(memshell/solver/mpi_session.h) must be alive");
  return static_cast<int>(MPI_Comm_c2f(MPI_COMM_SELF));
}
#else
/// The sequential MUMPS: its code for the (dummy) MPI_COMM_WORLD.
int self_communicator() { return -987654; }
#endif

// A pivot with |d| <= this times ||K|| (after MUMPS's scaling) counts as null. Above
// SparseCholesky's 1e-13: with pivoting, the last pivot of an exactly singular matrix
// carries the rounding of the 2x2 eliminations before it (measured about 2e-12 ||K|| on a
// random 20 x 20); a nonsingular K with so small a pivot loses 11 digits in its solves.
constexpr double null_pivot_threshold = 1e-11;

}  // namespace

struct SparseLdlt::Impl {
  DMUMPS_STRUC_C id{};
  std::vector<int> rows, cols;     // 1-based coordinates: the pattern, then the n diagonals
  std::vector<double> values;      // refilled per factorize (MUMPS sums duplicate entries)
  std::vector<int> perm_in;        // 1-based user pivot order (empty: MUMPS's)
  bool started = false;

  void call(int job) {
    id.job = job;
    dmumps_c(&id);
  }
  ~Impl() {
    if (started) call(-2);
  }
};

SparseLdlt::SparseLdlt(const assembly::SparsePattern& pattern, const std::vector<int>& order)
    : pattern_(pattern), impl_(std::make_unique<Impl>()) {
  const int n = pattern.size;
  const int nnz = pattern.nonzeros();
  Impl& m = *impl_;
  // The shift goes on n extra diagonal entries so that a pattern without some diagonal
  // entries can still be shifted.
  m.rows.reserve(nnz + n);
  m.cols.reserve(nnz + n);
  for (int j = 0; j < n; ++j)
    for (int e = pattern.column_starts[j]; e < pattern.column_starts[j + 1]; ++e) {
      m.rows.push_back(pattern.row_indices[e] + 1);
      m.cols.push_back(j + 1);
    }
  for (int j = 0; j < n; ++j) {
    m.rows.push_back(j + 1);
    m.cols.push_back(j + 1);
  }
  m.values.assign(m.rows.size(), 0.0);

  DMUMPS_STRUC_C& id = m.id;
  id.comm_fortran = self_communicator();
  id.par = 1;  // the host works (sequential)
  id.sym = 2;  // general symmetric: LDL^T with 1x1 and 2x2 pivots
  m.call(-1);
  if (info(id, 1) < 0)
    throw Error("MUMPS initialisation failed (INFO(1) = " + std::to_string(info(id, 1)) + ")");
  m.started = true;
  icntl(id, 1) = -1;  // no error, diagnostic or global output: failures go to status()
  icntl(id, 2) = -1;
  icntl(id, 3) = -1;
  icntl(id, 4) = 0;
  icntl(id, 13) = 1;   // no ScaLAPACK on the root front: INFOG(12) is then the exact count
  icntl(id, 14) = 50;  // workspace margin (%) over the analysis estimate
  icntl(id, 24) = 1;   // null pivot detection: a singular K is reported, not factored
  cntl(id, 3) = null_pivot_threshold;
  if (!order.empty()) {
    MEMSHELL_ASSERT(static_cast<int>(order.size()) == n, "pivot order of the wrong size");
    m.perm_in.resize(n);
    for (int i = 0; i < n; ++i) m.perm_in[i] = order[i] + 1;
    icntl(id, 7) = 1;  // the given order
    id.perm_in = m.perm_in.data();
  }
  id.n = n;
  id.nnz = static_cast<MUMPS_INT8>(m.rows.size());
  id.irn = m.rows.data();
  id.jcn = m.cols.data();
  id.a = m.values.data();
  m.call(1);
  if (info(id, 1) < 0)
    throw Error("MUMPS analysis of a " + std::to_string(n) + " matrix failed (INFO(1) = " +
                std::to_string(info(id, 1)) + ")");
}

SparseLdlt::~SparseLdlt() = default;

FactorStatus SparseLdlt::factorize(const Eigen::Ref<const Eigen::VectorXd>& values,
                                   double shift, int shifted_count) {
  MEMSHELL_ASSERT(values.size() == pattern_.nonzeros(), "value count mismatch");
  Impl& m = *impl_;
  const int n = size();
  shift_ = shift;
  inertia_ = Inertia{};
  if (!values.allFinite() || !std::isfinite(shift)) return status_ = FactorStatus::failed;
  std::copy(values.data(), values.data() + values.size(), m.values.begin());
  const int shifted = shifted_count < 0 ? n : std::min(shifted_count, n);
  std::fill(m.values.begin() + values.size(), m.values.begin() + values.size() + shifted, shift);
  std::fill(m.values.begin() + values.size() + shifted, m.values.end(), 0.0);
  m.id.a = m.values.data();
  // Out of workspace (INFO(1) = -8, -9): retry with a larger margin, as MUMPS's guide says.
  for (int attempt = 0; attempt < 4; ++attempt) {
    m.call(2);
    const int code = info(m.id, 1);
    if (code != -8 && code != -9) break;
    icntl(m.id, 14) *= 2;
  }
  const int code = info(m.id, 1);
  if (code == -10) {  // numerically singular without a detected null pivot
    inertia_.zero = n;
    return status_ = FactorStatus::singular;
  }
  if (code < 0) return status_ = FactorStatus::failed;
  inertia_.zero = infog(m.id, 28);
  inertia_.negative = infog(m.id, 12);
  inertia_.positive = n - inertia_.zero - inertia_.negative;
  return status_ = inertia_.zero > 0 ? FactorStatus::singular : FactorStatus::ok;
}

Eigen::MatrixXd SparseLdlt::solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const {
  MEMSHELL_ASSERT(status_ == FactorStatus::ok, "solve without a factorisation");
  Impl& m = *impl_;
  const int n = size();
  const int k = static_cast<int>(b.cols());
  Eigen::MatrixXd x = b;  // contiguous column-major copy, overwritten by the solution
  if (n == 0 || k == 0) return x;
  DMUMPS_STRUC_C& id = m.id;
  icntl(id, 20) = 0;  // dense right-hand sides
  icntl(id, 21) = 0;  // centralised solution, written over rhs
  id.nrhs = k;
  id.lrhs = n;
  id.rhs = x.data();
  m.call(3);
  id.rhs = nullptr;
  if (info(id, 1) < 0)
    throw Error("MUMPS solve failed (INFO(1) = " + std::to_string(info(id, 1)) + ")");
  return x;
}

}  // namespace memshell::solver
