// Patch gathering (loop_basis.h layout) and basis tabulation at quadrature points.
#include "memshell/discretisation/element_patch.h"

#include <Eigen/Geometry>

#include <string>
#include <utility>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"

namespace memshell::discretisation {
namespace {

using mesh::Connectivity;
using mesh::HalfedgeId;
using mesh::VertexId;

// Heads of the outgoing halfedges of tail(h), counter-clockwise, starting with head(h).
std::vector<VertexId> ring_from(const Connectivity& conn, HalfedgeId start,
                                const std::string& source) {
  std::vector<VertexId> ring;
  HalfedgeId h = start;
  do {
    ring.push_back(conn.head(h));
    const HalfedgeId p = Connectivity::prev(h);
    h = conn.twin(p);
    if (!h.valid()) {
      throw MeshError("vertex " + std::to_string(conn.tail(start).value) +
                          " of an integrated face has an open one-ring",
                      source, "vertex " + std::to_string(conn.tail(start).value));
    }
  } while (h != start && ring.size() <= 64);
  return ring;
}

}  // namespace

Eigen::Vector2d corner_parameter(int k) {
  return k == 0 ? Eigen::Vector2d(0, 0) : k == 1 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
}

Patch gather_patch(const ControlMesh& control, const Connectivity& conn, mesh::FaceId face) {
  const mesh::Face& F = control.mesh.faces[face];
  Patch p;
  p.face = face;
  int ev_count = 0;
  for (int k = 0; k < 3; ++k) {
    if (conn.valence(F[k]) != 6 || conn.is_boundary_vertex(F[k])) {
      ++ev_count;
      p.rotation = k;
    }
  }
  if (ev_count > 1) {
    throw MeshError("face " + std::to_string(face.value) +
                        " has more than one extraordinary vertex (control mesh not refined)",
                    control.mesh.source, "face " + std::to_string(face.value));
  }
  const HalfedgeId h = Connectivity::halfedge(face, p.rotation);  // v0 -> v1
  const std::vector<VertexId> r = ring_from(conn, h, control.mesh.source);
  p.valence = static_cast<int>(r.size());
  const HalfedgeId h1 = conn.twin(h);                         // v1 -> v0
  const HalfedgeId h2 = conn.twin(Connectivity::next(h));     // v2 -> v1
  if (!h1.valid() || !h2.valid()) {
    throw MeshError("face " + std::to_string(face.value) + " touches the control mesh's rim",
                    control.mesh.source, "face " + std::to_string(face.value));
  }
  const std::vector<VertexId> r1 = ring_from(conn, h1, control.mesh.source);
  const std::vector<VertexId> r2 = ring_from(conn, h2, control.mesh.source);
  MEMSHELL_ASSERT(r1.size() == 6 && r2.size() == 6, "regular neighbours of face " << face);
  const int n = p.valence;
  p.controls.reserve(n + 6);
  p.controls.push_back(F[p.rotation]);
  for (VertexId v : r) p.controls.push_back(v);
  // Ring of v1 from v0: v0, r_{n-1}, A, B, C, v2; ring of v2 from v1: v1, C, D, E, r_2, v0.
  p.controls.push_back(r1[2]);
  p.controls.push_back(r1[3]);
  p.controls.push_back(r1[4]);
  p.controls.push_back(r2[2]);
  p.controls.push_back(r2[3]);
  MEMSHELL_ASSERT(r1[1] == r[n - 1] && r1[5] == r[1] && r2[1] == r1[4] && r2[4] == r[2],
                  "patch layout of face " << face);
  return p;
}

ElementBasis evaluate_patch(const Patch& patch, const Eigen::MatrixX2d& params,
                            const std::vector<double>& weights) {
  ElementBasis eb;
  eb.controls = patch.controls;
  eb.weights = weights;
  eb.parameters = params;
  eb.face = patch.face;
  eb.set_values(evaluate_basis(patch.valence, params));
  return eb;
}

namespace {

ElementBasis element_of(const Patch& p, const BasisTable& t) {
  ElementBasis eb;
  eb.controls = p.controls;
  eb.weights = t.weights;
  eb.table = t.values;
  eb.parameters = t.parameters;
  eb.face = p.face;
  return eb;
}

}  // namespace

std::vector<ElementBasis> build_element_bases(const std::vector<Patch>& patches,
                                              const TriangleRule& rule,
                                              const RingQuadrature& rings, BasisTables& tables) {
  std::vector<ElementBasis> out;
  out.reserve(patches.size());
  for (const Patch& p : patches)
    out.push_back(element_of(p, tables.face(p.valence, rule, rings.depth_for(p.valence, rule.degree))));
  return out;
}

std::vector<ElementBasis> build_boundary_bases(const ControlMesh& control,
                                               const Connectivity& conn,
                                               const std::vector<Patch>& patches,
                                               const LineRule& rule, BasisTables& tables) {
  std::vector<ElementBasis> out;
  for (const Patch& p : patches) {
    for (int k = 0; k < 3; ++k) {
      // Local edge k of the rotated face runs from corner k to corner k+1.
      const HalfedgeId h = Connectivity::halfedge(p.face, (p.rotation + k) % 3);
      const HalfedgeId ht = conn.twin(h);
      if (ht.valid() && control.integrated[Connectivity::face(ht)]) continue;
      ElementBasis eb = element_of(p, tables.edge(p.valence, k, rule));
      // The face is counter-clockwise, so walking its edges in order keeps it on the left.
      eb.edge_direction = corner_parameter((k + 1) % 3) - corner_parameter(k);
      out.push_back(std::move(eb));
    }
  }
  return out;
}

}  // namespace memshell::discretisation
