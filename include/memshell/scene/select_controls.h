#pragma once
// Control points a region selector picks, for prescribed displacements and their reactions.
// A geometric region (center + radius, axis + radius, box, half space) selects every real
// (non-ghost) control point whose reference position lies in it. After a global Loop
// refinement of the control mesh (control_mesh.h: faces with two extraordinary vertices)
// the edge points between the selected input vertices are control points too; selecting
// them makes a displaced patch move rigidly, so the limit surface inside it (one ring in
// from its edge) is exactly translated (docs/tutorials/tether.md). Other kinds (loops,
// point, group, all) select the input vertices, whose control points keep their indices.

#include <vector>

#include <Eigen/Core>

#include "memshell/discretisation/control_mesh.h"
#include "memshell/discretisation/element_basis.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/scene/region_selector.h"

namespace memshell::scene {

/// Control points selected by `where`, sorted and unique; InputError if none.
/// @param[in] input     the input mesh (nm) the selector refers to
/// @param[in] loops     boundary loops of input
/// @param[in] control   its Loop control mesh (ghost flags)
/// @param[in] X         reference control points (n_control x 3, nm)
std::vector<discretisation::ControlId> select_controls(
    const mesh::TriangleMesh& input, const std::vector<std::vector<mesh::VertexId>>& loops,
    const discretisation::ControlMesh& control, const Eigen::MatrixX3d& X,
    const RegionSelector& where);

}  // namespace memshell::scene
