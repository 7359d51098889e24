#include "memshell/scene/case_mesh.h"

#include <cstdint>

#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/read_mesh.h"

namespace memshell::scene {

mesh::TriangleMesh build_case_mesh(const Case& c, const Log& log) {
  const MeshSpec& m = c.mesh;
  using G = MeshSpec::Generator;
  mesh::TriangleMesh out;
  switch (m.generator) {
    case G::none:
      out = mesh::io::read_mesh(m.resolved_file, log);
      break;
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
