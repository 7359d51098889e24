#include "memshell/output/mesh_report.h"

#include <cmath>
#include <optional>

#include "memshell/core/error.h"
#include "memshell/discretisation/control_mesh.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/io/self_intersections.h"

namespace memshell::output {

namespace {

/// JSON has no infinity: a zero-area triangle's aspect ratio is written as null.
nlohmann::json finite_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

/// Loop facts (the message in "error" if the control mesh cannot be built, e.g. a valence
/// above the tabulated maximum).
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

double loop_length(const mesh::TriangleMesh& m, const std::vector<mesh::VertexId>& loop) {
  double l = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    l += (m.positions[loop[(i + 1) % loop.size()]] - m.positions[loop[i]]).norm();
  return l;
}

nlohmann::json mesh_report(const mesh::TriangleMesh& m, const mesh::io::MeshReport& report,
                           const std::string& file, mesh::Topology* topo_out,
                           mesh::Quality* quality_out) {
  std::optional<mesh::Connectivity> conn;
  try {
    conn.emplace(m);
  } catch (const MeshError& e) {
    if (!e.file().empty()) throw;
    throw MeshError(e.what(), file, e.element());
  }
  const mesh::Topology topo = mesh::compute_topology(m, *conn);
  const mesh::Quality q = mesh::compute_quality(m, topo.closed);
  nlohmann::json j;
  j["file"] = file;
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
  const mesh::io::SelfIntersections crossings = mesh::io::find_self_intersections(m);
  j["self_intersections"] = {{"count", crossings.count}, {"pairs", nlohmann::json::array()}};
  for (const auto& c : crossings.pairs)
    j["self_intersections"]["pairs"].push_back(
        {{"faces", {c.first.value, c.second.value}},
         {"position", {c.position.x(), c.position.y(), c.position.z()}}});
  // The crossings count as problems of the mesh beside those its import found.
  std::vector<mesh::io::MeshProblem> problems = report.problems;
  for (auto& p : mesh::io::self_intersection_problems(crossings, mesh::io::ProblemAction::reported))
    problems.push_back(std::move(p));
  j["problems"] = nlohmann::json::array();
  for (const auto& p : problems)
    j["problems"].push_back({{"kind", p.kind},
                             {"action", mesh::io::to_string(p.action)},
                             {"element_type", p.element_type},
                             {"elements", p.elements},
                             {"count", p.count},
                             {"message", p.message}});
  if (topo_out) *topo_out = topo;
  if (quality_out) *quality_out = q;
  return j;
}

}  // namespace memshell::output
