// `memshell mesh repair MESH -o OUT [--remesh EDGE_LENGTH]`: removes degenerate and
// duplicate faces and isolated vertices (each with a warning), re-orients, reports the
// holes (boundary loops) and optionally remeshes isotropically, keeping the rims.

#include <iostream>
#include <optional>

#include "memshell/cli/commands.h"
#include "memshell/cli/mesh_argument.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/io/remesh_isotropic.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"
#include "memshell/scene/resource_estimate.h"

namespace memshell::cli {

int mesh_repair(const MeshRepairOptions& o) {
  if (!mesh::io::is_writable_mesh_extension(o.output))
    throw InputError("unknown output mesh format (expected .obj, .ply or .stl)", o.output, "-o");
  const Log log = stderr_log();
  mesh::io::CleanOptions clean;
  clean.remove_degenerate = true;
  mesh::TriangleMesh m = load_mesh_argument(o.mesh, log, clean, o.max_memory_bytes).mesh;

  auto topology_of = [&](const mesh::TriangleMesh& mm) {
    try {
      const mesh::Connectivity conn(mm);
      return mesh::compute_topology(mm, conn);
    } catch (const MeshError& e) {
      if (!e.file().empty()) throw;
      throw MeshError(e.what(), o.mesh);
    }
  };
  const mesh::Topology topo = topology_of(m);
  std::cout << "holes (boundary loops): " << topo.boundary_loops.size() << '\n';
  for (std::size_t i = 0; i < topo.boundary_loops.size(); ++i) {
    const auto& loop = topo.boundary_loops[i];
    double length = 0;
    for (std::size_t k = 0; k < loop.size(); ++k)
      length += (m.positions[loop[(k + 1) % loop.size()]] - m.positions[loop[k]]).norm();
    std::cout << "  loop " << i << ": " << loop.size() << " vertices, length " << length
              << " nm, from vertex " << loop.front() << " at "
              << mesh::io::format_point(m.positions[loop.front()]) << '\n';
  }

  if (o.remesh_edge_length) {
    mesh::io::RemeshOptions r;
    r.target_edge_length = *o.remesh_edge_length;
    const mesh::Quality before = mesh::compute_quality(m, false);
    // Faces of the remeshed surface predicted from its area before CGAL builds them.
    scene::require_within_budget(scene::estimate_remesh(before.area, r.target_edge_length),
                                 o.max_memory_bytes, o.mesh, "--remesh");
    try {
      m = mesh::io::remesh_isotropic(m, r);
    } catch (const Error&) {
      throw;
    } catch (const std::exception& e) {
      // CGAL's precondition failures (std::logic_error) on meshes it cannot remesh.
      throw MeshError(std::string("remeshing failed (") + e.what() + ")", o.mesh, "--remesh");
    }
    const mesh::Quality after = mesh::compute_quality(m, false);
    std::cout << "remeshed to edge length " << r.target_edge_length << " nm: mean edge "
              << before.mean_edge_length << " -> " << after.mean_edge_length << " nm, min angle "
              << before.min_angle_deg << " -> " << after.min_angle_deg << " deg\n";
    const mesh::Topology t2 = topology_of(m);
    if (t2.boundary_loops.size() != topo.boundary_loops.size() || t2.genus != topo.genus)
      log.warning(o.mesh + ": remeshing changed the topology (boundary loops " +
                  std::to_string(topo.boundary_loops.size()) + " -> " +
                  std::to_string(t2.boundary_loops.size()) + ", genus " + std::to_string(topo.genus) +
                  " -> " + std::to_string(t2.genus) + ")");
  }
  mesh::io::write_mesh(o.output, m);
  std::cout << "wrote " << o.output << ": " << m.vertex_count() << " vertices, " << m.face_count()
            << " faces\n";
  return 0;
}

}  // namespace memshell::cli
