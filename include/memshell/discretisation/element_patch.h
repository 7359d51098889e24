#pragma once
// Gathering of Loop patches and their basis data at quadrature points.
// For an integrated face of the control mesh, the face is rotated so that its
// extraordinary vertex (valence != 6, at most one after build_control_mesh) is v0, and the
// n + 6 control points are collected in the order of loop_basis.h from the one-rings of
// v0, v1 and v2 (counter-clockwise walks: next outgoing = twin(prev(h))).

#include <array>
#include <vector>

#include "memshell/discretisation/basis_tables.h"
#include "memshell/discretisation/control_mesh.h"
#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/quadrature.h"

namespace memshell::mesh {
class Connectivity;
}

namespace memshell::discretisation {

/// The control points of one face's patch.
struct Patch {
  mesh::FaceId face;
  int rotation = 0;  ///< local index (in the mesh face) of the patch's v0
  int valence = 6;   ///< valence n of v0
  std::vector<ControlId> controls;  ///< n + 6, loop_basis.h order
};

/// Gathers the patch of an integrated face.
/// @param[in] conn  connectivity of control.mesh
/// Throws MeshError if the face has more than one extraordinary vertex or a vertex
/// without a closed one-ring.
Patch gather_patch(const ControlMesh& control, const mesh::Connectivity& conn, mesh::FaceId face);

/// Basis of a patch at arbitrary parameters (rows: controls; 6 columns per point), in a
/// table of its own.
/// @param[in] params  np x 2 parameters (xi1, xi2) of the rotated face
ElementBasis evaluate_patch(const Patch& patch, const Eigen::MatrixX2d& params,
                            const std::vector<double>& weights);

/// Basis data of every integrated face, in face order: at the triangle rule's points on
/// faces whose v0 is regular, at the points of ring_rule(rule, rings.depth_for(n, rule.degree)) on
/// faces at a vertex of valence n != 6 (quadrature.h). The basis columns are those of
/// `tables` (one per valence and depth, shared by the faces).
std::vector<ElementBasis> build_element_bases(const std::vector<Patch>& patches,
                                              const TriangleRule& rule,
                                              const RingQuadrature& rings, BasisTables& tables);

/// Basis data along every boundary edge of the real surface (an edge of an integrated face
/// whose other side is a ghost triangle), at Gauss-Legendre points t in [0, 1]; weights
/// sum to 1 (multiply by |a_alpha t^alpha| to get arc length); edge_direction is the
/// parametric tangent with the surface to its left. Columns shared per (valence, local
/// edge) through `tables`.
std::vector<ElementBasis> build_boundary_bases(const ControlMesh& control,
                                               const mesh::Connectivity& conn,
                                               const std::vector<Patch>& patches,
                                               const LineRule& rule, BasisTables& tables);

/// Parameter of local corner k (0, 1, 2) of the rotated face: (0,0), (1,0), (0,1).
Eigen::Vector2d corner_parameter(int k);

}  // namespace memshell::discretisation
