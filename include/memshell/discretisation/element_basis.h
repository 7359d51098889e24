#pragma once
// The discretisation's product that assembly and physics consume: for each integrated
// element (a surface triangle or a boundary edge of the control mesh), the control points
// it depends on and the Loop basis columns at its quadrature points. Precomputed once per
// mesh (basis values do not change when control points move). The basis columns depend
// only on the element's kind (the valence of its extraordinary vertex, the rule, the ring
// depth, the boundary edge), not on its geometry, so every element of one kind points to
// one immutable table (basis_tables.h): a face at a vertex of valence 7 holds 186 points of
// 13 x 6 numbers, which copied per face made the basis data of a random Delaunay sphere
// hundreds of MB and the assembly stream them from memory.

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/ids.h"

namespace memshell::discretisation {

/// Index of a control point (a vertex of the control mesh, which includes ghost
/// vertices outside open boundaries). Control points are the unknowns: 3 dofs each.
using ControlId = mesh::VertexId;

/// Basis data of one element.
struct ElementBasis {
  /// The n control points this element depends on, in the order of the rows of values.
  std::vector<ControlId> controls;
  /// Quadrature weights in the element's parameter domain (they sum to 1/2 for a
  /// triangle, to 1 for an edge); multiply by the area element (surface) or by
  /// |dx/dt| (boundary curve) to integrate over the surface.
  std::vector<double> weights;
  /// n x (6 * nq), shared by the elements of one kind (read-only, so the parallel
  /// assembly reads it from every thread): the columns 6q .. 6q+5 of quadrature point q
  /// hold N, N_1, N_2, N_11, N_12, N_22 (derivatives with respect to xi1, xi2). Null for
  /// items without quadrature points of their own (node patches).
  std::shared_ptr<const Eigen::MatrixXd> table;
  /// Boundary edges only: parametric direction (dxi1/dt, dxi2/dt) of the edge, with the
  /// surface to the left of the curve's tangent a_alpha t^alpha.
  Eigen::Vector2d edge_direction = Eigen::Vector2d::Zero();
  /// Parameter (xi1, xi2) of each quadrature point (nq x 2), for fields and output.
  Eigen::MatrixX2d parameters;
  /// The mesh face this element integrates over (in the control mesh), for regions.
  mesh::FaceId face;

  int quadrature_count() const { return static_cast<int>(weights.size()); }
  /// The basis columns (n x 6 nq); the element must have a table.
  const Eigen::MatrixXd& values() const { return *table; }
  /// Gives the element a table of its own (synthetic elements of tests and tools).
  void set_values(Eigen::MatrixXd v) {
    table = std::make_shared<const Eigen::MatrixXd>(std::move(v));
  }
  /// The n x 6 basis block of quadrature point q.
  auto at(int q) const { return values().middleCols(6 * q, 6); }
};

}  // namespace memshell::discretisation
