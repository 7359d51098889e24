#pragma once
// Smallest eigenpairs of a Hessian constrained by rows inside the matrix as well as by
// global constraints: the mesh gauge's system (assembly/mesh_gauge.h). The constrained
// Hessian is H on T = null(J) ∩ null(C^T), J the p embedded rows, C the m global
// constraint gradients; its eigenpairs are those of eigen_analysis.h's (1) with C replaced
// by [C, J^T].
//
// Method: shift-invert Lanczos as in eigen_analysis.h, the operator x -> y the x block of
//     [H - sigma I   J^T   C] [y]   [x]
//     [J             0     0] [w] = [0]
//     [C^T           0     0] [z]   [0],
// i.e. y = Z (Z^T (H - sigma I) Z)^{-1} Z^T x: symmetric, zero on the complement of T, and
// 1 / (mu - sigma) on T, so no projection is needed (the first application puts the start
// in T). The bordered matrix is factorised by the LDL^T with the grouped pivot order
// (SparseLdlt), C by its Schur complement; the number of eigenvalues below sigma is
// neg(bordered) - p - neg(S) (kkt_solver.h), and sigma moves down until it is 0.

#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/sparse_pattern.h"
#include "memshell/solver/eigen_analysis.h"

namespace memshell::solver {

/// @param[in] bordered  upper-triangular CSC pattern of [H J^T; J 0] (n + p)
/// @param[in] values    its values (H's, then J's rows with their zero diagonal)
/// @param[in] embedded  p, the rows of J (the last p unknowns)
/// @param[in] c         n x m global constraint gradients (m may be 0)
/// @param[in] order     pivot order for the LDL^T (grouped_amd_order), or empty
/// @return values ascending, vectors n x count (unit, in T); multipliers are zero
EigenResult smallest_bordered_eigenpairs(const assembly::SparsePattern& bordered,
                                         const Eigen::VectorXd& values, int embedded,
                                         const Eigen::MatrixXd& c, const std::vector<int>& order,
                                         const EigenOptions& options = {});

}  // namespace memshell::solver
