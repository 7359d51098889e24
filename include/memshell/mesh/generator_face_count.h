#pragma once
// Face counts that the mesh generators (generators.h) will produce, predicted from their
// parameters alone, so that a size guard can refuse a mesh before it is built. The
// predictions follow the generators' constructions: exact for the icosphere, cube sphere
// and torus, the area over the area of an equilateral triangle of the target edge length
// for the meshed disk, annulus and tube (within a few percent of the generated count).

#include <cstddef>

namespace memshell::mesh {

/// 20 * 4^level faces. @param[in] level  subdivision level (>= 0)
double icosphere_face_count(int level);

/// 12 n^2 faces (n x n quads per cube side, two triangles each).
double cube_sphere_face_count(int n);

/// 2 n_major n_minor faces.
double torus_face_count(int n_major, int n_minor);

/// Faces of a triangulated region of `area` nm^2 with target edge length `h` nm: area /
/// (sqrt(3)/4 h^2). Returns +inf for h <= 0 or non-finite inputs.
double triangulated_face_count(double area, double h);

/// Faces of the disk generator: radius R nm, edge length h nm (h_outer > 0: graded linearly
/// in the radius to h_outer at the rim, as the generator grades it).
double disk_face_count(double R, double h, double h_outer = 0.0);

/// Faces of the annulus generator: radii r < R nm, edge length h (h_outer as for the disk).
double annulus_face_count(double r, double R, double h, double h_outer = 0.0);

/// Faces of the tube generator: radius R, length L, edge length h (nm).
double tube_face_count(double R, double L, double h);

}  // namespace memshell::mesh
