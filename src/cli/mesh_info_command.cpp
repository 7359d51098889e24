// `memshell mesh info MESH [--json]`: topology, quality and the problems found on import
// (docs/design.md, command-line contract). A mesh that cannot be used throws MeshError (exit 2).
// MESH may also be a generator spec (memshell/mesh/generator_spec.h), e.g.
// "icosphere:R=1,level=2". The "loop_subdivision" block reports what the Loop discretisation will
// do with the mesh (control_mesh.h): extraordinary vertices (control valence != 6; a boundary
// vertex with k faces has control valence k + 3), faces with two or more of them, and
// whether one global subdivision of the control mesh will therefore be applied.
// "self_intersections" lists the intersecting face pairs (CGAL PMP, mesh/io/self_intersections.h)
// with a point of each intersection; they also count as a reported problem.

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "memshell/cli/commands.h"
#include "memshell/cli/mesh_argument.h"
#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"
#include "memshell/output/mesh_report.h"

namespace memshell::cli {

int mesh_info(const MeshInfoOptions& o) {
  const Log log = stderr_log();
  const mesh::io::ImportResult imported = load_mesh_argument(o.mesh, log, {}, o.max_memory_bytes);
  const mesh::TriangleMesh& m = imported.mesh;
  mesh::Topology topo;
  mesh::Quality q;
  const nlohmann::json j = output::mesh_report(m, imported.report, o.mesh, &topo, &q);

  if (o.json) {
    std::cout << j.dump(2) << '\n';
    return 0;
  }
  std::ostringstream os;
  os << "mesh: " << o.mesh << '\n'
     << "vertices: " << topo.vertices << "  edges: " << topo.edges << "  faces: " << topo.faces << '\n'
     << "components: " << topo.components << "  euler characteristic: " << topo.euler_characteristic
     << "  genus: " << topo.genus << '\n'
     << "closed: " << (topo.closed ? "yes" : "no") << "  oriented: yes\n"
     << "boundary loops: " << topo.boundary_loops.size() << '\n';
  for (std::size_t i = 0; i < topo.boundary_loops.size(); ++i) {
    const auto& loop = topo.boundary_loops[i];
    os << "  loop " << i << ": " << loop.size() << " vertices, length " << output::loop_length(m, loop)
       << " nm, from vertex " << loop.front() << '\n';
  }
  os << "valence histogram:";
  for (const auto& [valence, count] : topo.valence_histogram) os << ' ' << valence << ':' << count;
  os << '\n'
     << "min angle: " << q.min_angle_deg << " deg  max aspect ratio: " << q.max_aspect_ratio << '\n'
     << "bbox: " << mesh::io::format_point(q.bbox.min()) << " - " << mesh::io::format_point(q.bbox.max())
     << '\n'
     << "area: " << q.area << " nm^2";
  if (topo.closed && q.volume) os << "  volume: " << *q.volume << " nm^3";
  const nlohmann::json& lf = j["loop_subdivision"];
  if (lf.contains("error")) {
    os << '\n' << "loop: not evaluable: " << lf["error"].get<std::string>();
  } else {
    os << '\n'
       << "loop: " << lf["extraordinary_vertices"] << " extraordinary vertices, "
       << lf["multi_extraordinary_faces"] << " faces with 2+ of them, global subdivision: "
       << (lf["global_subdivision"].get<bool>() ? "yes" : "no") << ", " << lf["control_points"]
       << " control points (" << lf["ghost_control_points"] << " ghosts)";
  }
  const nlohmann::json& crossings = j["self_intersections"];
  os << '\n' << "self-intersections: " << crossings["count"];
  if (!crossings["pairs"].empty()) {
    const nlohmann::json& c = crossings["pairs"].front();
    const nlohmann::json& x = c["position"];
    os << " (first: faces " << c["faces"][0] << " and " << c["faces"][1] << " at "
       << mesh::io::format_point(Eigen::Vector3d(x[0].get<double>(), x[1].get<double>(),
                                                 x[2].get<double>()))
       << ")";
  }
  os << '\n' << "problems: " << j["problems"].size() << '\n';
  for (const auto& p : j["problems"])
    os << "  " << p["kind"].get<std::string>() << " (" << p["action"].get<std::string>()
       << "): " << p["message"].get<std::string>() << '\n';
  std::cout << os.str();
  return 0;
}

}  // namespace memshell::cli
