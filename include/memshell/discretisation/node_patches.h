#pragma once
// Node patches ("vertex stars") for terms whose value at a node depends on several
// elements: the weak local area constraint g_a = int N_a (J - 1) dA_ref of
// physics/weak_local_area.h. A node patch of node a is the set of integrated faces on which
// the multiplier basis function N_a is non-zero, the union of their Loop patches' control
// points (what the Hessian of g_a^2 couples: beyond one element's patch), and N_a at each
// member's quadrature points.
//
// Multiplier basis N_a: the P1 hat of a vertex of a triangle mesh over the parametric
// domain of the control faces (barycentric coordinates in each face; the face rotation of
// the patch is undone: corner j of the rotated face is F[(rotation + j) % 3] with weight
// 1 - xi1 - xi2, xi1, xi2 for j = 0, 1, 2). Why P1 and not the Loop basis of a: the Loop
// basis is the displacement's own space (equal order, no inf-sup margin) and has a support
// of two rings (patch unions of three rings); the hat has one ring, sums to 1 (so
// sum_a g_a is the total area change) and is non-negative (lumped masses m_a > 0).
// Two meshes for the hats (MultiplierMesh):
//  - control: the hats of the control mesh's vertices that are corners of integrated faces
//    (one multiplier per real control point);
//  - input: the hats of the input mesh after one global Loop subdivision of the control mesh
//    (mesh.refine = 1): a coarse hat is the fine P1 function with value 1 at the input vertex
//    and 1/2 at the edge points of its edges (its fine neighbours: after one subdivision an
//    old vertex is adjacent to edge points only), a "subgrid" Taylor-Hood pair (Bressan and
//    Sangalli 2013): the multiplier lives on a mesh twice as coarse as the displacement's.
//    Without a subdivision it is the control space; more than one is refused.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/discretisation/control_mesh.h"
#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/element_patch.h"

namespace memshell::discretisation {

enum class MultiplierMesh { control, input };

/// "control" | "input"; throws InputError (key `key`) otherwise.
MultiplierMesh parse_multiplier_mesh(const std::string& name, const std::string& key);
const char* to_string(MultiplierMesh m);

/// One node's patch.
struct NodePatch {
  /// The node: a control point (MultiplierMesh::control) or an input vertex (input).
  ControlId node;
  /// The union of the member elements' control points, ascending: the rows of the node
  /// patch's x in ElementState.
  std::vector<ControlId> controls;
  /// Member surface elements (indices into the element vector), ascending.
  std::vector<int> elements;
  /// Per member: row in `controls` of each of the element's control points.
  std::vector<std::vector<int>> rows;
  /// Per member: N_a at each of the element's quadrature points (dimensionless, in [0, 1]).
  std::vector<Eigen::VectorXd> hats;
};

/// All node patches of a surface, with their own copy of the member element bases.
struct NodePatches {
  std::vector<NodePatch> patches;
  /// The surface element bases the patches refer to (a copy of LoopSurface::elements()).
  std::vector<ElementBasis> elements;
  MultiplierMesh mesh = MultiplierMesh::control;

  int size() const { return static_cast<int>(patches.size()); }
  /// The patches as assembler work items: controls only (no quadrature points of their own).
  std::vector<ElementBasis> assembly_items() const;
  /// Largest union of controls.
  int max_controls() const;
};

/// Builds the node patches of every node whose hat is non-zero on an integrated face.
/// @param[in] control   control mesh of the surface (LoopSurface::control_mesh())
/// @param[in] patches   patches of the integrated faces (LoopSurface::patches())
/// @param[in] elements  their basis data, same order (LoopSurface::elements())
/// @param[in] mesh      where the hats live (see above)
/// Throws InputError for MultiplierMesh::input on a control mesh subdivided more than once.
NodePatches build_node_patches(const ControlMesh& control, const std::vector<Patch>& patches,
                               const std::vector<ElementBasis>& elements, MultiplierMesh mesh);

}  // namespace memshell::discretisation
