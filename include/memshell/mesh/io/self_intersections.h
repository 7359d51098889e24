#pragma once
// Self-intersection test of a triangle mesh with CGAL's Polygon_mesh_processing
// (self_intersections: box intersection of the face bounding boxes, then exact triangle
// predicates). Two faces intersect if they share a point other than the vertices or the
// edge they have in common; each pair is reported with a point of the intersection.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/io/mesh_problem.h"
#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh::io {

/// One pair of intersecting faces.
struct SelfIntersection {
  FaceId first;              ///< the smaller face id
  FaceId second;             ///< the larger face id
  Eigen::Vector3d position;  ///< a point where they intersect (nm): the centroid of the
                             ///< intersection (a point, segment or polygon)
};

struct SelfIntersections {
  std::size_t count = 0;                ///< number of intersecting face pairs
  std::vector<SelfIntersection> pairs;  ///< the first max_listed pairs by (first, second)
};

/// Finds the intersecting face pairs of `mesh`.
/// @param[in] mesh        manifold, consistently oriented triangle mesh (nm); throws
///                        MeshError (file = mesh.source) otherwise
/// @param[in] max_listed  pairs kept with their position (all are counted)
/// @return count 0 and no pairs for a mesh without self-intersections
SelfIntersections find_self_intersections(const TriangleMesh& mesh,
                                          std::size_t max_listed = MeshProblem::max_listed);

/// The pairs as a MeshProblem of kind "self_intersection" (element type "face_pair"),
/// with the first pair and its position in the message; nothing if count is 0.
/// @param[in] action  reported (mesh info) or rejected (a run that refuses the mesh)
std::vector<MeshProblem> self_intersection_problems(const SelfIntersections& found,
                                                    ProblemAction action);

}  // namespace memshell::mesh::io
