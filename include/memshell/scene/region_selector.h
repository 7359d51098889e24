#pragma once
// Region selectors resolved on a mesh: the vertices, faces or boundary loop a case-file
// selector (model/region_selector.h) picks. They work on generated and imported meshes
// alike. Selecting nothing is an InputError naming the case-file key that defined the
// selector.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/ids.h"
#include "memshell/mesh/triangle_mesh.h"
#include "memshell/model/region_selector.h"
#include "memshell/scene/case.h"

namespace memshell::scene {

/// Vertices selected, sorted and unique. Throws InputError (selector's file/key/line) if
/// none is selected or a loop index/name does not exist.
/// @param[in] loops  boundary loops of mesh (Connectivity::boundary_loops())
std::vector<mesh::VertexId> select_vertices(const mesh::TriangleMesh& mesh,
                                            const std::vector<std::vector<mesh::VertexId>>& loops,
                                            const RegionSelector& selector);

/// Faces selected: for `group`, the group's faces; for loops, the faces with an edge on
/// the loop; otherwise the faces whose three corners are selected. Sorted, unique,
/// InputError if empty.
std::vector<mesh::FaceId> select_faces(const mesh::TriangleMesh& mesh,
                                       const std::vector<std::vector<mesh::VertexId>>& loops,
                                       const RegionSelector& selector);

/// Index into loops of the loop a loop-kind selector picks (InputError if none).
int select_loop(const mesh::TriangleMesh& mesh,
                const std::vector<std::vector<mesh::VertexId>>& loops,
                const RegionSelector& selector);

}  // namespace memshell::scene
