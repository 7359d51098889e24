#pragma once
// The facts `memshell mesh info --json` prints about a mesh (docs/reference/output-files.md):
// counts, topology, boundary loops, valences, quality, bounding box, area and volume, the
// Loop control mesh it makes, its self-intersecting face pairs (CGAL PMP), and the problems
// its import found (the self-intersections among them). One builder for the
// command line and the Python package.

#include <string>

#include <nlohmann/json.hpp>

#include "memshell/mesh/io/mesh_problem.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"
#include "memshell/mesh/triangle_mesh.h"

namespace memshell::output {

/// @param[in] file    the mesh's name in the report and in errors
/// @param[out] topo, quality  if non-null: the topology and quality the report is made of
/// @throws MeshError naming file (and the element) if the mesh is not manifold and oriented
nlohmann::json mesh_report(const mesh::TriangleMesh& m, const mesh::io::MeshReport& report,
                           const std::string& file, mesh::Topology* topo = nullptr,
                           mesh::Quality* quality = nullptr);

/// The length of a boundary loop (nm).
double loop_length(const mesh::TriangleMesh& m, const std::vector<mesh::VertexId>& loop);

}  // namespace memshell::output
