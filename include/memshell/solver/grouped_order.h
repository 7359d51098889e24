#pragma once
// A pivot order that keeps groups of unknowns together: the groups are ordered by AMD
// (SuiteSparse) on their adjacency graph, and each group's unknowns follow one another in
// the given order. For a bordered saddle-point matrix [K J^T; J 0] whose constraint rows
// belong to a control point (the mesh gauge), grouping a control point's dofs with its rows
// puts each zero-diagonal row in the same front as the dofs it pivots with, so that the
// LDL^T finds its 2 x 2 pivots there instead of delaying them (measured: docs/solver.md,
// "The mesh gauge").

#include <vector>

#include "memshell/assembly/sparse_pattern.h"

namespace memshell::solver {

/// @param[in] pattern  upper-triangular CSC pattern of the matrix
/// @param[in] group    the group of each unknown (0 .. groups - 1), unknowns listed in the
///                     order they take within their group
/// @return order[i] = position of unknown i in the pivot order (0-based)
std::vector<int> grouped_amd_order(const assembly::SparsePattern& pattern,
                                   const std::vector<int>& group);

}  // namespace memshell::solver
