#pragma once
// The fixed control-point dofs that remove the rigid-body modes of a surface nothing
// anchors (scene.h "Rigid-body modes"). Every term is invariant under rigid motions of the
// control points, so the fixed values select a frame, not a shape.

#include <vector>

#include <Eigen/Core>

#include "memshell/assembly/problem.h"
#include "memshell/core/log.h"
#include "memshell/discretisation/control_mesh.h"
#include "memshell/mesh/triangle_mesh.h"

namespace memshell::scene {

/// 3-2-1: a (xyz) farthest from the centroid, b farthest from a (the two components other
/// than the one most along b - a), c farthest from the line ab (the component along the
/// normal of abc). Candidates are the non-ghost control points of the input vertices.
/// @throws MeshError with fewer than three candidates
std::vector<assembly::FixedDof> rigid_body_dofs(const mesh::TriangleMesh& mesh,
                                                const discretisation::ControlMesh& control,
                                                const Eigen::MatrixX3d& X0, const Log& log);

/// A rim that slides in the plane perpendicular to `axis` leaves the two in-plane
/// translations and the rotation about the axis free: the in-plane components of the point
/// nearest the centroid, and the component across ab of the point b farthest from it.
/// @throws MeshError with fewer than two candidates
std::vector<assembly::FixedDof> in_plane_rigid_dofs(const mesh::TriangleMesh& mesh,
                                                    const discretisation::ControlMesh& control,
                                                    const Eigen::MatrixX3d& X0, int axis,
                                                    const Log& log);

}  // namespace memshell::scene
