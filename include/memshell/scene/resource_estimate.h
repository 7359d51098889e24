#pragma once
// Resource estimates made before any work starts, so that a run, a limit surface or a
// remeshing that cannot fit in memory is refused at once (InputError naming the key and
// the estimate, exit 2) instead of growing until the machine swaps or a library fails.
//
// Run (and limit-surface) estimate, from the size of the input mesh and the Loop stencil:
//  - control points: the input vertices, one ghost per boundary edge (control_mesh.h), then
//    each global Loop subdivision adds one point per edge (V' = V + E, E' = 2E + 3F,
//    F' = 4F); the control mesh is subdivided max(mesh.refine, 1 if a face has two or more
//    extraordinary vertices else 0) times;
//  - Hessian nonzeros: a control point couples to the points of every 12-point patch it is
//    in (its two-ring, 37 points on a regular mesh), 3 x 3 per pair, upper triangle stored:
//    about 168 scalar nonzeros per control point (docs/performance.md, "One Newton iteration");
//  - peak memory: bytes_per_control_point_* per control point (assembly values and pattern,
//    the supernodal factor, the basis at the quadrature points, eigen solver vectors) on top
//    of the process's base, fitted to the peak RSS of `memshell run` (its unit test checks the
//    prediction against a measured peak within a factor 2), plus per continuation step the
//    case copy and the step record kept for the outputs.
// Remeshing estimate: faces = area / (sqrt(3)/4 h^2), bytes_per_remeshed_face each.

#include <cstddef>
#include <string>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::scene {

/// What a run is predicted to need.
struct ResourceEstimate {
  double faces = 0;              ///< integrated + ghost faces of the control mesh
  double control_points = 0;     ///< unknown points (x 3 = dofs)
  double hessian_nonzeros = 0;   ///< scalar nonzeros of the Hessian's upper triangle
  double steps = 0;              ///< continuation steps held in memory
  double peak_bytes = 0;         ///< predicted peak resident memory (bytes)
  /// "4.1e+06 control points, 6.9e+08 Hessian nonzeros, predicted peak memory 180 GiB"
  std::string describe() const;
};

/// Size of an input mesh, as the estimate needs it.
struct MeshSize {
  double vertices = 0;
  double faces = 0;
  double boundary_edges = 0;     ///< 0 for a closed surface
  bool adjacent_extraordinary = true;  ///< a face has >= 2 vertices of valence != 6
};

/// The size of a mesh: vertices, faces, boundary edges, and whether a face joins two
/// extraordinary vertices (valence != 6, counted by incident faces; on an open mesh the
/// ghost layer makes rim vertices irregular, so the answer is then yes).
MeshSize mesh_size(const mesh::TriangleMesh& m);

/// Per-control-point bytes of the run model at 1000 control points (see the file comment),
/// for open and closed surfaces; they grow by 15 % per doubling of the control points.
/// Measured peak RSS of `memshell run` (one step, one thread): cases/demo.toml (open disk)
/// with 1.1e3, 3.9e3, 1.5e4 control points 60, 214, 930 MiB; cases/sphere_relax.toml
/// (closed, area and volume constraints) with 642, 2562 control points 66, 255 MiB.
inline constexpr double bytes_per_control_point_open = 40.0 * 1024.0;
inline constexpr double bytes_per_control_point_closed = 64.0 * 1024.0;
/// Bytes of the process before the mesh is read (libraries, OpenBLAS buffers).
inline constexpr double base_bytes = 24.0 * 1024.0 * 1024.0;
/// Bytes per continuation step (the step's case and its history/summary record).
inline constexpr double bytes_per_step = 16.0 * 1024.0;
/// Bytes per face of the isotropic remesher (CGAL surface mesh, its trees and maps).
inline constexpr double bytes_per_remeshed_face = 1024.0;

/// @param[in] mesh     input mesh size
/// @param[in] refine   mesh.refine (global Loop subdivisions asked for, >= 0)
/// @param[in] steps    continuation steps (1 for a single solve)
ResourceEstimate estimate_run(const MeshSize& mesh, int refine, double steps = 1);

/// Bytes per face of a mesh held with its connectivity and control mesh (mesh commands).
inline constexpr double bytes_per_mesh_face = 2048.0;

/// A mesh of `faces` faces generated or read, with its connectivity (no limit surface).
ResourceEstimate estimate_mesh(double faces);

/// Bytes of an import per byte of the mesh file (the importer holds the file's text and its
/// scene; a 280 MB ASCII STL of 1.3e6 faces peaks at 540 MB).
inline constexpr double import_bytes_per_file_byte = 2.5;

/// Reading a mesh file of `file_bytes` bytes (checked before it is read).
ResourceEstimate estimate_import(double file_bytes);

/// Remeshing a surface of `area` nm^2 to target edge length `edge_length` nm.
ResourceEstimate estimate_remesh(double area, double edge_length);

/// Installed physical memory in bytes (sysconf), 0 if unknown.
double physical_memory_bytes();

/// The budget: `max_memory_bytes` if > 0, else 80 % of the physical memory (unlimited if
/// that is unknown).
double memory_budget(double max_memory_bytes = 0);

/// Throws InputError (file, key, line) naming the estimate and the budget when
/// e.peak_bytes exceeds memory_budget(max_memory_bytes).
void require_within_budget(const ResourceEstimate& e, double max_memory_bytes,
                           const std::string& file, const std::string& key, int line = 0);

/// "512 MiB", "3.2 GiB", "1.5e+03 TiB"
std::string format_bytes(double bytes);

/// Parses a memory size: a number of bytes with an optional K, M, G or T suffix (binary
/// multiples, optionally followed by "B" or "iB"), e.g. "8G", "512MiB", "2.5e9". Throws
/// InputError (key = `flag`) for anything else, zero or a negative size.
double parse_memory_size(const std::string& text, const std::string& flag);

}  // namespace memshell::scene
