#pragma once
// Mesh generators for case files and tests: spheres (icosphere, cube sphere), flat disk
// and annulus (unstructured, near-uniform or radially graded edge length), open tube, torus; plus two
// perturbations (tangential jitter, random edge flips) that make meshes irregular so
// that tests exercise extraordinary vertices of the Loop basis.
//
// Every generated mesh is consistently oriented: outward normals for closed surfaces
// and the tube, +z normals for flat patches. mesh.source holds a description such as
// "icosphere(radius=1, level=3)" and mesh.named_loops names each boundary loop by one of
// its vertices ("outer", "inner", "bottom", "top"). Lengths are in nm.

#include <cstdint>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh {

/// Subdivided icosahedron projected onto the sphere |x| = radius, centred at the origin.
/// 10*4^level + 2 vertices: 12 of valence 5 (the icosahedron's), all others valence 6.
/// @param[in] radius  sphere radius (nm), > 0
/// @param[in] level   number of 1-to-4 subdivisions, 0..8 (0: the icosahedron)
TriangleMesh icosphere(double radius, int level);

/// Cube with an n x n grid per face, each quad split along one diagonal, projected onto
/// the sphere with the equiangular (tan) map so that cells are near-uniform. 6 n^2 + 2
/// vertices; the diagonals are chosen so that the 8 cube corners have valences
/// 3, 4, 4, 4, 5, 5, 5, 6 and every other vertex valence 6.
/// @param[in] radius  sphere radius (nm), > 0
/// @param[in] n       grid cells per cube edge, >= 1
TriangleMesh cube_sphere(double radius, int n);

/// Fastest allowed grading of disk() and annulus(): |outer_edge_length - h| may be at most
/// this fraction of the meshed width (radius, or outer - inner). Measured: up to dh/dr = 0.3
/// every angle stays above 20 degrees (0.4: 16 degrees at the rims).
inline constexpr double max_edge_length_grading = 0.3;

/// Unstructured flat disk in the plane z = 0, centred at the origin, normal +z.
/// Concentric rings (spacing ~h, ~2 pi r / h points each, so valences vary), improved by
/// Laplacian smoothing and Delaunay flips; every angle exceeds 25 degrees. The rim is
/// the loop "outer" (counter-clockwise seen from +z).
/// Graded (outer_edge_length > 0 and != h): the edge length grows (or shrinks) linearly in
/// the radius, h(r) = h + (outer_edge_length - h) r / radius, so h(ring k) grows
/// geometrically ring by ring; smoothing weights edges by 1/h(r) so the grading survives;
/// every angle exceeds 20 degrees.
/// @param[in] radius              disk radius (nm), > 0
/// @param[in] target_edge_length  h (nm) at the centre, 0 < h <= radius
/// @param[in] outer_edge_length   edge length at the rim (nm), 0 < . <= radius; 0: uniform h.
///                                |outer_edge_length - h| <= max_edge_length_grading * radius
/// @param[in] regular_rims        the ring inside the rim gets the rim's point count and no
///                                edge of the rim strip is flipped, so every rim vertex has
///                                3 faces: the Loop limit rim is then smooth (with k != 3
///                                faces a rim vertex makes a tangent kink,
///                                docs/convergence.md "Boundary rims")
TriangleMesh disk(double radius, double target_edge_length, double outer_edge_length = 0.0,
                  bool regular_rims = false);

/// Unstructured flat annulus inner <= |x| <= outer in z = 0, normal +z, as disk(); loops
/// "inner" (clockwise seen from +z: the surface lies to its left) and "outer". Graded as
/// disk(): h(r) = h + (outer_edge_length - h) (r - inner) / (outer - inner).
/// @param[in] inner,outer         radii (nm), 0 < inner < outer
/// @param[in] target_edge_length  h (nm) at the inner rim, 0 < h <= outer - inner
/// @param[in] outer_edge_length   edge length at the outer rim (nm), 0 < . <= outer - inner;
///                                0: uniform h. |outer_edge_length - h| <=
///                                max_edge_length_grading * (outer - inner)
TriangleMesh annulus(double inner, double outer, double target_edge_length,
                     double outer_edge_length = 0.0, bool regular_rims = false);

/// Open cylinder x^2 + y^2 = radius^2, 0 <= z <= length, outward normals. Rings of equal
/// size, staggered by half a spacing, so triangles are near-equilateral and interior
/// vertices have valence 6. Loops "bottom" (z = 0) and "top" (z = length).
/// @param[in] radius              cylinder radius (nm), > 0
/// @param[in] length              length along z (nm), > 0
/// @param[in] target_edge_length  h (nm), > 0; at least 3 points per ring, 1 ring interval
TriangleMesh tube(double radius, double length, double target_edge_length);

/// Torus ((R + r cos phi) cos theta, (R + r cos phi) sin theta, r sin phi), outward
/// normals, n_major x n_minor grid, each quad split along the same diagonal (valence 6).
/// @param[in] R        major radius (nm), > r
/// @param[in] r        minor radius (nm), > 0
/// @param[in] n_major  segments around the z axis, >= 3
/// @param[in] n_minor  segments around the tube, >= 3
TriangleMesh torus(double R, double r, int n_major, int n_minor);

/// How jitter_vertices keeps a vertex on the surface.
enum class JitterMode {
  tangential,   ///< move in the tangent plane of the vertex normal (planar meshes stay planar)
  keep_radius,  ///< tangential, then back to the vertex's distance from the origin (spheres)
};

/// Random tangential displacement of every interior vertex (boundary vertices stay, so
/// rims keep their shape). The displacement is uniform in a disk of radius
/// relative_amplitude times the shortest edge at the vertex, so no triangle inverts for
/// relative_amplitude < 0.5. Deterministic for a given seed.
/// @param[in,out] mesh                positions are changed, faces are not
/// @param[in]     relative_amplitude  fraction of the local shortest edge, in [0, 0.5)
/// @param[in]     seed                random seed
/// @param[in]     mode                how to stay on the surface
void jitter_vertices(TriangleMesh& mesh, double relative_amplitude, std::uint64_t seed,
                     JitterMode mode = JitterMode::tangential);

/// Flips about fraction * (number of interior edges) randomly chosen interior edges to
/// produce irregular valences. Only safe flips are made: the new edge must not exist,
/// both end vertices keep valence >= 4, both new triangles keep every angle >= 20
/// degrees, and the dihedral across the new edge stays below 30 degrees (no folding).
/// Each face takes part in at most one flip. Deterministic for a given seed.
/// @param[in,out] mesh      faces are changed (positions are not); orientation is kept
/// @param[in]     fraction  fraction of interior edges to try, in [0, 1]
/// @param[in]     seed      random seed
/// @return number of flips made
int random_edge_flips(TriangleMesh& mesh, double fraction, std::uint64_t seed);

/// The deliberate distortion of the generator specs and of a case's [mesh] flips / jitter /
/// seed (one convention, so that both give the same mesh): random_edge_flips(fraction
/// `flips`, `seed`), then jitter_vertices(`jitter`, seed + 1, mode); each skipped when 0.
void distort_mesh(TriangleMesh& mesh, double flips, double jitter, std::uint64_t seed,
                  JitterMode mode);

}  // namespace memshell::mesh
