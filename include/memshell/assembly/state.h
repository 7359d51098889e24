#pragma once
// The mutable state of a membrane solve: current and reference control points and the
// Lagrange multipliers of the global constraints. Everything that changes during a run
// lives here (the Assembler holds only the fixed problem structure), so a State is a
// plain copyable value: the load stepper keeps the last converged one, a scene can
// checkpoint it and restart from it.

#include <Eigen/Core>

namespace memshell::assembly {

struct State {
  /// control_count x 3 current control points (nm), row = ControlId.
  Eigen::MatrixX3d x;
  /// control_count x 3 reference control points (nm), the configuration terms such as
  /// shear stabilisation measure strain against. Re-referencing (X = x after a converged
  /// step) is the caller's choice; see Assembler::rereference.
  Eigen::MatrixX3d X;
  /// One Lagrange multiplier per global constraint, in Assembler order. Units are
  /// energy / quantity: pN/nm for an area constraint (a tension), pN/nm^2 for a volume
  /// constraint (a pressure). Sign: L = E + sum_k lambda_k (G_k - G_k0).
  Eigen::VectorXd multipliers;
  /// Multipliers of the mesh gauge's rows (assembly/mesh_gauge.h; empty without a gauge),
  /// in the tangent frames of the solve that made them (pN per pN of row value).
  Eigen::VectorXd gauge;
};

}  // namespace memshell::assembly
