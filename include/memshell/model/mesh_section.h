#pragma once
// [mesh]: the membrane surface, a mesh file or a generated surface; its schema and
// its parser (mesh_section.cpp).

#include <string>

#include <Eigen/Core>

#include "memshell/model/key_schema.h"

namespace memshell::model {

/// [mesh]: a file (path relative to the case file) or a generator.
struct MeshSpec {
  enum class Generator { none, icosphere, disk, annulus, tube, torus };
  std::string file;           ///< as written in the case file ("" with a generator)
  std::string resolved_file;  ///< file resolved against the case file's directory
  Generator generator = Generator::none;
  double radius = 0.0;                              ///< nm: icosphere, disk, tube
  int level = 0;                                    ///< icosphere subdivision level
  double edge_length = 0.0;                         ///< nm: disk, annulus, tube target edge length
  double edge_length_outer = 0.0;  ///< nm: disk, annulus edge length at the outer rim (0: uniform)
  bool regular_rims = false;       ///< disk, annulus: 3 faces per rim vertex (mesh/generators.h)
  double inner = 0.0;                               ///< nm: annulus inner radius
  double outer = 0.0;                               ///< nm: annulus outer radius
  double length = 0.0;                              ///< nm: tube length
  double R = 0.0;                                   ///< nm: torus major radius
  double r = 0.0;                                   ///< nm: torus minor radius
  int n_major = 0;                                  ///< torus segments around the major circle
  int n_minor = 0;                                  ///< torus segments around the tube
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< per-axis scaling (ellipsoids)
  enum class Fit { normal, interpolate, control };
  /// normal: limit points moved along the normals into the vertices' tangent planes (rims
  /// interpolated); interpolate: limit points at the vertices; control: vertices are the
  /// control points (discretisation/loop_surface.h).
  Fit fit = Fit::normal;
  int refine = 0;              ///< global Loop subdivision levels of the control mesh
  /// Deliberate distortion (tools/stress, mesh/generators.h): the fraction of interior
  /// edges to try flipping (valence spread), then a random in-plane vertex move of up to
  /// `jitter` times the shortest incident edge (icosphere: kept on the sphere).
  double flips = 0.0;
  double jitter = 0.0;
  int seed = 1;  ///< seed of flips (seed) and jitter (seed + 1), as the generator specs
};

/// The declared keys of [mesh] (docs/case-reference.md).
SectionSchema mesh_schema();
/// Parse [mesh]; mesh.file is resolved against the directory of `file` and must exist.
MeshSpec parse_mesh(const Section& s, const std::string& file);
std::string to_string(MeshSpec::Generator g);

}  // namespace memshell::model
