#pragma once
// Random Delaunay sphere: random points on the sphere |x| = R triangulated as their convex
// hull (for points on a sphere the hull faces are exactly the spherical Delaunay
// triangles: a face's circumscribed plane circle is empty of other points). Used to test
// the Loop discretisation on meshes with no structure at all: valences typically 4..9, no regular pattern.
//
// The hull is a small incremental one (O(n^2), fine up to ~10^4 points) written here in
// the mesh stage rather than with CGAL in mesh/io so that generator specs
// (generator_spec.h, also in this stage) can build it without linking CGAL.

#include <cstdint>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh {

/// @param[in] radius      sphere radius (nm), > 0
/// @param[in] points      number of vertices, >= 4 (the mesh has 2 points - 4 faces)
/// @param[in] seed        random seed (deterministic for a given seed)
/// @param[in] separation  minimum distance between points as a fraction of the mean
///                        spacing sqrt(4 pi R^2 / points), in [0, 0.7]: 0 gives uniform
///                        random points (arbitrarily thin triangles), ~0.5 a Poisson-disk
///                        like sample (dart throwing) with bounded angles
/// @return closed genus-0 mesh, outward counter-clockwise faces; throws InputError for
///         parameters out of range
TriangleMesh random_delaunay_sphere(double radius, int points, std::uint64_t seed,
                                    double separation = 0.0);

}  // namespace memshell::mesh
