#pragma once
// The current and reference control points of one element, in the element's control
// order: what a physics term needs for an ElementState outside the assembler's own loop
// (measures, multiplier updates).

#include <Eigen/Core>

#include "memshell/assembly/state.h"
#include "memshell/discretisation/element_basis.h"

namespace memshell::assembly {

/// @param[out] x, X  n x 3 (n = e.controls.size()), resized here (nm)
inline void gather_controls(const discretisation::ElementBasis& e, const State& s,
                            Eigen::MatrixX3d& x, Eigen::MatrixX3d& X) {
  const auto n = static_cast<Eigen::Index>(e.controls.size());
  x.resize(n, 3);
  X.resize(n, 3);
  for (Eigen::Index a = 0; a < n; ++a) {
    x.row(a) = s.x.row(e.controls[a].value);
    X.row(a) = s.X.row(e.controls[a].value);
  }
}

}  // namespace memshell::assembly
