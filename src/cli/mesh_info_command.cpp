// `memshell mesh info MESH [--json]`: topology, quality and the problems found on import
// (docs/design.md, command-line contract). A mesh that cannot be used throws MeshError (exit 2).
// MESH may also be a generator spec (memshell/mesh/generator_spec.h), e.g.
// "icosphere:R=1,level=2". The "loop_subdivision" block reports what the Loop discretisation will
// do with the mesh (control_mesh.h): extraordinary vertices (control valence != 6; a boundary
// vertex with k faces has control valence k + 3), faces with two or more of them, and
// whether one global subdivision of the control mesh will therefore be applied.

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
#include "memshell/discretisation/control_mesh.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"

namespace memshell::cli {

namespace {

double loop_length(const mesh::TriangleMesh& m, const std::vector<mesh::VertexId>& loop) {
  double l = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    l += (m.positions[loop[(i + 1) % loop.size()]] - m.positions[loop[i]]).norm();
  return l;
}

/// JSON has no infinity: a zero-area triangle's aspect ratio is written as null.
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

/// Loop facts (null if the control mesh cannot be built, e.g. a valence above the
/// tabulated maximum; the message is then in "error").
nlohmann::json loop_facts(const mesh::TriangleMesh& m) {
  discretisation::ControlMesh cm;
  try {
    cm = discretisation::build_control_mesh(m);
  } catch (const MeshError& e) {
    return {{"error", e.what()}};
  }
  // Old vertices keep their index and valence through the ghost layer and refinement;
  // every input vertex has a closed one-ring in the control mesh, so its valence is the
  // number of control faces around it.
  std::vector<int> faces_at(cm.input_vertex_count, 0);
  for (const auto& f : cm.mesh.faces)
    for (const mesh::VertexId v : f)
      if (v.index() < cm.input_vertex_count) ++faces_at[v.index()];
  int extraordinary = 0;
  for (const int k : faces_at) extraordinary += k != 6;
  return {{"extraordinary_vertices", extraordinary},
          {"multi_extraordinary_faces", cm.multi_ev_faces},
          {"global_subdivision", cm.subdivision_steps > 0},
          {"global_subdivisions", cm.subdivision_steps},
          {"control_points", cm.mesh.vertex_count()},
          {"ghost_control_points", cm.ghost_count}};
}

}  // namespace

int mesh_info(const MeshInfoOptions& o) {
  const Log log = stderr_log();
  const mesh::io::ImportResult imported = load_mesh_argument(o.mesh, log, {}, o.max_memory_bytes);
  const mesh::TriangleMesh& m = imported.mesh;
  std::optional<mesh::Connectivity> conn;
  try {
    conn.emplace(m);
  } catch (const MeshError& e) {
    if (!e.file().empty()) throw;
    throw MeshError(e.what(), o.mesh);
  }
  const mesh::Topology topo = mesh::compute_topology(m, *conn);
  const mesh::Quality q = mesh::compute_quality(m, topo.closed);

  nlohmann::json j;
  j["file"] = o.mesh;
  j["vertices"] = topo.vertices;
  j["faces"] = topo.faces;
  j["edges"] = topo.edges;
  j["boundary_loops"] = nlohmann::json::array();
  for (const auto& loop : topo.boundary_loops)
    j["boundary_loops"].push_back({{"vertices", loop.size()},
                                   {"first_vertex", loop.empty() ? -1 : loop.front().value},
                                   {"length", loop_length(m, loop)}});
  j["components"] = topo.components;
  j["genus"] = topo.genus;
  j["euler_characteristic"] = topo.euler_characteristic;
  j["closed"] = topo.closed;
  // Connectivity accepts only consistently oriented meshes; the importer re-orients.
  j["oriented"] = true;
  j["valence_histogram"] = nlohmann::json::object();
  for (const auto& [valence, count] : topo.valence_histogram)
    j["valence_histogram"][std::to_string(valence)] = count;
  j["min_angle_deg"] = q.min_angle_deg;
  j["max_aspect_ratio"] = finite_or_null(q.max_aspect_ratio);
  j["bbox"] = {{"min", {q.bbox.min().x(), q.bbox.min().y(), q.bbox.min().z()}},
               {"max", {q.bbox.max().x(), q.bbox.max().y(), q.bbox.max().z()}}};
  j["area"] = q.area;
  if (topo.closed && q.volume) j["volume"] = *q.volume;
  j["loop_subdivision"] = loop_facts(m);
  j["problems"] = nlohmann::json::array();
  for (const auto& p : imported.report.problems)
    j["problems"].push_back({{"kind", p.kind},
                             {"action", mesh::io::to_string(p.action)},
                             {"element_type", p.element_type},
                             {"elements", p.elements},
                             {"count", p.count},
                             {"message", p.message}});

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
    os << "  loop " << i << ": " << loop.size() << " vertices, length " << loop_length(m, loop)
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
  os << '\n' << "problems: " << imported.report.problems.size() << '\n';
  for (const auto& p : imported.report.problems)
    os << "  " << p.kind << " (" << mesh::io::to_string(p.action) << "): " << p.message << '\n';
  std::cout << os.str();
  return 0;
}

}  // namespace memshell::cli
