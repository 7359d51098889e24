#pragma once
// The pieces an Assembler is built from, after MFEM's NonlinearForm: a list of terms,
// each optionally limited to a subset of its domain's elements; Dirichlet conditions on
// single dofs; global constraints G_k(x) = G_k0 enforced by Lagrange multipliers.

#include <optional>
#include <string>
#include <vector>

#include "memshell/discretisation/element_basis.h"
#include "memshell/physics/term.h"

namespace memshell::assembly {

/// A term integrated over its domain (term->domain()): all elements, or only the listed
/// ones (indices into the surface or boundary element vector of that domain).
/// Non-owning: the scene owns the term and must outlive the Assembler.
struct TermBinding {
  const physics::Term* term = nullptr;
  std::optional<std::vector<int>> elements;
};

/// A global constraint G(x) = target, where G is the "energy" of a quantity term summed
/// over its elements (e.g. the enclosed volume in nm^3, the area in nm^2). The Lagrangian
/// is L = E + lambda (G - target); lambda is reported as the tension (area) or pressure
/// (volume) with that sign convention.
struct GlobalConstraint {
  std::string name;
  const physics::Term* quantity = nullptr;
  double target = 0.0;
  std::optional<std::vector<int>> elements;
};

/// A Dirichlet condition on one component of one control point (eliminated from the
/// system; the value is written into the state before each solve).
struct FixedDof {
  discretisation::ControlId control;
  /// 0, 1, 2 for x, y, z.
  int component = 0;
  /// Prescribed coordinate (nm).
  double value = 0.0;
};

/// Global dof index of a control point component: layout (x0, y0, z0, x1, ...).
inline int dof_index(discretisation::ControlId c, int component) {
  return 3 * c.value + component;
}

}  // namespace memshell::assembly
