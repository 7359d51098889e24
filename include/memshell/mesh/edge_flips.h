#pragma once
// Edge flips on a triangle mesh's face list (positions untouched, orientation kept):
// the Delaunay flip used by the disk and annulus generators to remove the poor
// triangles of rounded ring sizes. random_edge_flips (generators.h) shares the flip.

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh {

/// Flips interior edges whose two opposite angles sum to more than pi (the Delaunay
/// criterion measured on the embedded triangles) until none is left, or max_rounds
/// rounds (each round flips an independent set of edges, no face twice). Flips that
/// would duplicate an edge or leave a vertex with valence below 3 are skipped. Meant for
/// flat or nearly flat meshes, where such flips never fold the surface.
/// @param[in,out] mesh        faces change, face count and orientation are kept
/// @param[in]     max_rounds  upper bound on the number of rounds
/// @param[in]     keep_boundary_stars  skip flips that change a boundary vertex's faces
/// @return number of flips made
int delaunay_flips(TriangleMesh& mesh, int max_rounds = 100, bool keep_boundary_stars = false);

}  // namespace memshell::mesh
