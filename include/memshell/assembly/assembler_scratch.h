#pragma once
// The Assembler's per-thread buffers (assembler.h), shared by its element loop
// (assembler.cpp) and its fused jet path (fused_assembly.cpp); not part of the interface.

#include <algorithm>
#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/assembler.h"

namespace memshell::assembly {

// Per-thread buffers, sized for the largest element once per assemble() call.
struct Assembler::Scratch {
  Eigen::MatrixX3d x, X;
  Eigen::VectorXd g_term, g_sum;
  Eigen::MatrixXd h_term, h_sum;
  std::vector<int> local_free;
  // Fused path (assemble_fused): jets of all points (3 x 6 nq), jet gradients per point
  // (6 nq x 3, row 6q + k, column c) for the energy and each constraint, the half-contracted
  // Hessian Z (3n x 3 * 6nq, rows (c, i), columns (d, q, l)) and its product (3n x 3n,
  // rows (c, i), columns (d, j)), per-task energies.
  Eigen::MatrixXd jx, jX, gm, cgm, Z, hp, gl;
  std::vector<double> task_energy;
  Scratch(int max_controls, int max_points, int constraints, int max_tasks)
      : x(max_controls, 3),
        X(max_controls, 3),
        g_term(3 * max_controls),
        g_sum(3 * max_controls),
        h_term(3 * max_controls, 3 * max_controls),
        h_sum(3 * max_controls, 3 * max_controls),
        local_free(3 * max_controls),
        jx(3, 6 * max_points),
        jX(3, 6 * max_points),
        gm(6 * max_points, 3),
        cgm(6 * max_points, 3 * std::max(constraints, 1)),
        Z(3 * max_controls, 18 * max_points),
        hp(3 * max_controls, 3 * max_controls),
        gl(max_controls, 3 * std::max(constraints, 1)),
        task_energy(max_tasks) {}
};

}  // namespace memshell::assembly
