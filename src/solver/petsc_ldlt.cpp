#include "memshell/solver/petsc_ldlt.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "memshell/core/error.h"

#ifdef MEMSHELL_PETSC
#include <petscmat.h>
#endif

namespace memshell::solver {

#ifdef MEMSHELL_PETSC

namespace {

// As SparseLdlt (sparse_ldlt.cpp says why): a pivot with |d| <= this times ||K|| is null.
constexpr double null_pivot_threshold = 1e-11;

void check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw Error(std::string("PETSc: ") + what + " failed (" + (text ? text : "unknown error") + ")");
}

}  // namespace

struct PetscLdlt::Impl {
  Mat a = nullptr, f = nullptr;
  Vec b = nullptr, x = nullptr, whole = nullptr;  // whole: x gathered on every process
  VecScatter to_whole = nullptr;
  PetscInt first = 0, last = 0;
  // The owned rows of the upper triangle, CSR with global columns ascending; source[k] is
  // the entry's index in the pattern's values, -1 for a diagonal the pattern lacks.
  std::vector<PetscInt> row_starts, columns;
  std::vector<int> source;
  std::vector<PetscScalar> row_values;
  int margin = 50;  // ICNTL(14), raised when MUMPS runs out of workspace
  MatFactorInfo info{};

  ~Impl() {
    if (to_whole) VecScatterDestroy(&to_whole);
    if (whole) VecDestroy(&whole);
    if (x) VecDestroy(&x);
    if (b) VecDestroy(&b);
    if (f) MatDestroy(&f);
    if (a) MatDestroy(&a);
  }

  void owned_rows(const assembly::SparsePattern& p);
  void create_matrix(PetscInt n);
  void create_factor();
  /// Puts row_values into the matrix (this process's rows) and assembles it.
  void set_values();
};

void PetscLdlt::Impl::set_values() {
  for (PetscInt r = 0; r < last - first; ++r) {
    const PetscInt row = first + r, k0 = row_starts[r];
    check(MatSetValues(a, 1, &row, row_starts[r + 1] - k0, columns.data() + k0,
                       row_values.data() + k0, INSERT_VALUES),
          "MatSetValues");
  }
  check(MatAssemblyBegin(a, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(a, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
}

void PetscLdlt::Impl::owned_rows(const assembly::SparsePattern& p) {
  const PetscInt local = last - first;
  std::vector<std::vector<std::pair<PetscInt, int>>> rows(local);
  for (int j = 0; j < p.size; ++j)
    for (int e = p.column_starts[j]; e < p.column_starts[j + 1]; ++e) {
      const int i = p.row_indices[e];
      if (i >= first && i < last) rows[i - first].emplace_back(j, e);
    }
  row_starts.assign(1, 0);
  for (PetscInt r = 0; r < local; ++r) {
    auto& row = rows[r];
    std::sort(row.begin(), row.end());
    // The shift needs a diagonal entry in every row.
    if (row.empty() || row.front().first != first + r) row.insert(row.begin(), {first + r, -1});
    for (const auto& [column, e] : row) {
      columns.push_back(column);
      source.push_back(e);
    }
    row_starts.push_back(static_cast<PetscInt>(columns.size()));
  }
  row_values.resize(columns.size());
}

void PetscLdlt::Impl::create_matrix(PetscInt n) {
  const PetscInt local = last - first;
  // Exact preallocation: the upper triangle's entries of each row inside and right of the
  // diagonal block.
  std::vector<PetscInt> d_nnz(local, 0), o_nnz(local, 0);
  for (PetscInt r = 0; r < local; ++r)
    for (PetscInt k = row_starts[r]; k < row_starts[r + 1]; ++k)
      ++(columns[k] < last ? d_nnz[r] : o_nnz[r]);
  check(MatCreate(PETSC_COMM_WORLD, &a), "MatCreate");
  check(MatSetSizes(a, local, local, n, n), "MatSetSizes");
  check(MatSetType(a, MATSBAIJ), "MatSetType");
  check(MatSeqSBAIJSetPreallocation(a, 1, 0, d_nnz.data()), "MatSeqSBAIJSetPreallocation");
  check(MatMPISBAIJSetPreallocation(a, 1, 0, d_nnz.data(), 0, o_nnz.data()),
        "MatMPISBAIJSetPreallocation");
  check(MatSetOption(a, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE), "MatSetOption");
  check(MatCreateVecs(a, &x, &b), "MatCreateVecs");
  check(VecScatterCreateToAll(x, &to_whole, &whole), "VecScatterCreateToAll");
}

void PetscLdlt::Impl::create_factor() {
  check(MatGetFactor(a, MATSOLVERMUMPS, MAT_FACTOR_CHOLESKY, &f), "MatGetFactor (MUMPS)");
  // SYM = 2 (the matrix is not flagged positive definite); every parameter set here, none
  // read from PETSc's options (mpi_session.h).
  check(MatMumpsSetIcntl(f, 4, 0), "ICNTL(4)");    // no diagnostics
  check(MatMumpsSetIcntl(f, 13, 1), "ICNTL(13)");  // no ScaLAPACK root: INFOG(12) exact
  check(MatMumpsSetIcntl(f, 14, margin), "ICNTL(14)");
  check(MatMumpsSetIcntl(f, 24, 1), "ICNTL(24)");  // null pivots detected and counted
  check(MatMumpsSetCntl(f, 3, null_pivot_threshold), "CNTL(3)");
  check(MatFactorInfoInitialize(&info), "MatFactorInfoInitialize");
  check(MatCholeskyFactorSymbolic(f, a, nullptr, &info), "the MUMPS analysis");
}

PetscLdlt::PetscLdlt(const assembly::SparsePattern& pattern)
    : pattern_(pattern), impl_(std::make_unique<Impl>()) {
  PetscBool initialised = PETSC_FALSE;
  PetscInitialized(&initialised);
  if (!initialised)
    throw Error("the PETSc backend needs an MpiSession (memshell/solver/mpi_session.h)");
  Impl& m = *impl_;
  const PetscInt n = pattern.size;
  PetscMPIInt rank = 0, processes = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &processes);
  // Contiguous blocks of rows, the first n % processes one row longer.
  const PetscInt base = n / processes, extra = n % processes;
  m.first = rank * base + std::min<PetscInt>(rank, extra);
  m.last = m.first + base + (rank < extra ? 1 : 0);
  m.owned_rows(pattern);
  m.create_matrix(n);
  // MUMPS analyses the pattern only, but PETSc assembles the matrix before: zeros will do.
  std::fill(m.row_values.begin(), m.row_values.end(), 0.0);
  m.set_values();
  m.create_factor();
}

PetscLdlt::~PetscLdlt() = default;

int PetscLdlt::first_row() const { return static_cast<int>(impl_->first); }
int PetscLdlt::last_row() const { return static_cast<int>(impl_->last); }

FactorStatus PetscLdlt::factorize(const Eigen::Ref<const Eigen::VectorXd>& values, double shift,
                                  int shifted_count) {
  MEMSHELL_ASSERT(values.size() == pattern_.nonzeros(), "value count mismatch");
  Impl& m = *impl_;
  inertia_ = Inertia{};
  const int n = size();
  const PetscInt shifted = shifted_count < 0 ? n : std::min(shifted_count, n);
  bool finite = std::isfinite(shift);
  for (PetscInt r = 0; r < m.last - m.first; ++r) {
    const PetscInt row = m.first + r;
    for (PetscInt k = m.row_starts[r]; k < m.row_starts[r + 1]; ++k) {
      double v = m.source[k] >= 0 ? values[m.source[k]] : 0.0;
      if (m.columns[k] == row && row < shifted) v += shift;
      finite = finite && std::isfinite(v);
      m.row_values[k] = v;
    }
  }
  // The decision is the same on every process, so that all take the same path.
  int all_finite = finite ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &all_finite, 1, MPI_INT, MPI_LAND, PETSC_COMM_WORLD);
  if (!all_finite) return status_ = FactorStatus::failed;
  m.set_values();
  // Out of workspace (INFOG(1) = -8, -9): again with a larger margin, as MUMPS's guide says.
  PetscInt code = 0;
  for (int attempt = 0; attempt < 4; ++attempt) {
    check(MatCholeskyFactorNumeric(m.f, m.a, &m.info), "the MUMPS factorisation");
    check(MatMumpsGetInfog(m.f, 1, &code), "INFOG(1)");
    if (code != -8 && code != -9) break;
    m.margin *= 2;
    check(MatMumpsSetIcntl(m.f, 14, m.margin), "ICNTL(14)");
  }
  if (code == -10) {  // numerically singular without a detected null pivot
    inertia_.zero = n;
    return status_ = FactorStatus::singular;
  }
  if (code < 0) return status_ = FactorStatus::failed;
  PetscInt negative = 0, zero = 0, positive = 0;
  check(MatGetInertia(m.f, &negative, &zero, &positive), "MatGetInertia");
  inertia_ = Inertia{static_cast<int>(negative), static_cast<int>(zero), static_cast<int>(positive)};
  return status_ = inertia_.zero > 0 ? FactorStatus::singular : FactorStatus::ok;
}

FactorStatistics PetscLdlt::statistics() const {
  FactorStatistics out;
  PetscInt entries = 0, max_mib = 0, total_mib = 0;
  PetscReal flops = 0.0;
  check(MatMumpsGetInfog(impl_->f, 29, &entries), "INFOG(29)");
  check(MatMumpsGetInfog(impl_->f, 21, &max_mib), "INFOG(21)");
  check(MatMumpsGetInfog(impl_->f, 22, &total_mib), "INFOG(22)");
  check(MatMumpsGetRinfog(impl_->f, 3, &flops), "RINFOG(3)");
  // (MUMPS: a negative count is in millions.)
  out.entries = entries < 0 ? -1e6 * static_cast<double>(entries) : static_cast<double>(entries);
  out.flops = flops;
  out.peak_mb_max = static_cast<double>(max_mib);
  out.peak_mb_total = static_cast<double>(total_mib);
  return out;
}

Eigen::MatrixXd PetscLdlt::solve(const Eigen::Ref<const Eigen::MatrixXd>& b) const {
  MEMSHELL_ASSERT(status_ == FactorStatus::ok, "solve without a factorisation");
  Impl& m = *impl_;
  const int n = size();
  Eigen::MatrixXd out(n, b.cols());
  for (Eigen::Index k = 0; k < b.cols(); ++k) {
    PetscScalar* local = nullptr;
    check(VecGetArray(m.b, &local), "VecGetArray");
    for (PetscInt i = m.first; i < m.last; ++i) local[i - m.first] = b(i, k);
    check(VecRestoreArray(m.b, &local), "VecRestoreArray");
    check(MatSolve(m.f, m.b, m.x), "the MUMPS solve");
    check(VecScatterBegin(m.to_whole, m.x, m.whole, INSERT_VALUES, SCATTER_FORWARD), "VecScatter");
    check(VecScatterEnd(m.to_whole, m.x, m.whole, INSERT_VALUES, SCATTER_FORWARD), "VecScatter");
    const PetscScalar* whole = nullptr;
    check(VecGetArrayRead(m.whole, &whole), "VecGetArrayRead");
    std::copy(whole, whole + n, out.col(k).data());
    check(VecRestoreArrayRead(m.whole, &whole), "VecRestoreArrayRead");
  }
  return out;
}

#else

struct PetscLdlt::Impl {};

PetscLdlt::PetscLdlt(const assembly::SparsePattern& pattern) : pattern_(pattern) {
  throw Error("this build has no PETSc backend (configure with MEMSHELL_PETSC=ON)");
}
PetscLdlt::~PetscLdlt() = default;
FactorStatistics PetscLdlt::statistics() const { throw Error("this build has no PETSc backend"); }
int PetscLdlt::first_row() const { return 0; }
int PetscLdlt::last_row() const { return size(); }
// (Unreachable: the constructor throws.)
FactorStatus PetscLdlt::factorize(const Eigen::Ref<const Eigen::VectorXd>&, double, int) {
  throw Error("this build has no PETSc backend");
}
Eigen::MatrixXd PetscLdlt::solve(const Eigen::Ref<const Eigen::MatrixXd>&) const {
  throw Error("this build has no PETSc backend");
}

#endif

}  // namespace memshell::solver
