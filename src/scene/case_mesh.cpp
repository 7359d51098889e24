#include "memshell/scene/case_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>

#include "memshell/mesh/generator_face_count.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::scene {

namespace {

constexpr double pi = 3.14159265358979323846;
using G = MeshSpec::Generator;

/// The mesh size a generator will produce, from its parameters, and the key that sets it.
struct PredictedSize {
  MeshSize size;
  const char* key = "mesh";
};

PredictedSize predict_generated(const MeshSpec& m) {
  PredictedSize p;
  const double h_rim = m.edge_length_outer > 0 ? m.edge_length_outer : m.edge_length;
  const bool graded_finer = m.edge_length_outer > 0 && m.edge_length_outer < m.edge_length;
  double boundary = 0;
  switch (m.generator) {
    case G::none:
      break;
    case G::icosphere:
      p.size.faces = mesh::icosphere_face_count(m.level);
      p.key = "mesh.level";
      break;
    case G::torus:
      p.size.faces = mesh::torus_face_count(m.n_major, m.n_minor);
      p.key = "mesh.n_major";
      break;
    case G::disk:
      p.size.faces = mesh::disk_face_count(m.radius, m.edge_length, m.edge_length_outer);
      boundary = 2 * pi * m.radius / h_rim;
      p.key = graded_finer ? "mesh.edge_length_outer" : "mesh.edge_length";
      break;
    case G::annulus:
      p.size.faces = mesh::annulus_face_count(m.inner, m.outer, m.edge_length, m.edge_length_outer);
      boundary = 2 * pi * (m.inner + m.outer) / std::min(m.edge_length, h_rim);
      p.key = graded_finer ? "mesh.edge_length_outer" : "mesh.edge_length";
      break;
    case G::tube:
      p.size.faces = mesh::tube_face_count(m.radius, m.length, m.edge_length);
      boundary = 4 * pi * m.radius / m.edge_length;
      p.key = "mesh.edge_length";
      break;
  }
  p.size.boundary_edges = std::isfinite(boundary) ? boundary : p.size.faces;
  p.size.vertices = p.size.faces / 2 + p.size.boundary_edges;
  // The generated spheres and tori have no two extraordinary vertices on one face; the
  // meshed planar regions do (docs/performance.md: the disk is refined once).
  p.size.adjacent_extraordinary = m.generator != G::icosphere && m.generator != G::torus;
  return p;
}

/// Refuses the run when its estimate exceeds the budget, naming the key that makes it so:
/// the mesh size key, else mesh.refine, else continuation.steps.
void check_estimate(const Case& c, const MeshSize& size, const char* size_key,
                    double max_memory_bytes) {
  const double steps = static_cast<double>(c.continuation.values.size());
  const double budget = memory_budget(max_memory_bytes);
  const char* key = size_key;
  if (estimate_run(size, 0, 1).peak_bytes <= budget)
    key = estimate_run(size, c.mesh.refine, 1).peak_bytes > budget ? "mesh.refine"
                                                                     : "continuation.steps";
  const std::string k = key;
  require_within_budget(estimate_run(size, c.mesh.refine, steps), max_memory_bytes, c.file, k,
                        c.line(k));
}

}  // namespace

mesh::TriangleMesh build_case_mesh(const Case& c, const Log& log, double max_memory_bytes) {
  const MeshSpec& m = c.mesh;
  // Generated meshes are estimated from their parameters before they are built.
  if (m.generator != G::none) {
    const PredictedSize p = predict_generated(m);
    check_estimate(c, p.size, p.key, max_memory_bytes);
  }
  mesh::TriangleMesh out;
  switch (m.generator) {
    case G::none: {
      std::error_code ec;
      const auto bytes = std::filesystem::file_size(m.resolved_file, ec);
      if (!ec)
        require_within_budget(estimate_import(static_cast<double>(bytes)), max_memory_bytes,
                              c.file, "mesh.file", c.line("mesh.file"));
      out = mesh::io::read_mesh(m.resolved_file, log);
      break;
    }
    case G::icosphere:
      out = mesh::icosphere(m.radius, m.level);
      break;
    case G::disk:
      out = mesh::disk(m.radius, m.edge_length, m.edge_length_outer, m.regular_rims);
      break;
    case G::annulus:
      out = mesh::annulus(m.inner, m.outer, m.edge_length, m.edge_length_outer, m.regular_rims);
      break;
    case G::tube:
      out = mesh::tube(m.radius, m.length, m.edge_length);
      break;
    case G::torus:
      out = mesh::torus(m.R, m.r, m.n_major, m.n_minor);
      break;
  }
  // The estimate from the mesh itself (an imported file is known only now).
  check_estimate(c, mesh_size(out), m.generator == G::none ? "mesh.file" : predict_generated(m).key,
                 max_memory_bytes);
  // The generator specs' distortion (mesh::distort_mesh), so that a case and the spec
  // "disk:...,flips=F,jitter=J,seed=S" of `memshell mesh info` give the same mesh.
  mesh::distort_mesh(
      out, m.flips, m.jitter, static_cast<std::uint64_t>(m.seed),
      m.generator == G::icosphere ? mesh::JitterMode::keep_radius : mesh::JitterMode::tangential);
  // Scaling keeps the orientation (all factors > 0, checked by the parser).
  if (m.scale != Eigen::Vector3d::Ones())
    for (auto& x : out.positions) x = x.cwiseProduct(m.scale);
  return out;
}

}  // namespace memshell::scene
