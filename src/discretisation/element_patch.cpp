// Patch gathering (loop_basis.h layout) and basis tabulation at quadrature points.
#include "memshell/discretisation/element_patch.h"

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <utility>

#include "memshell/core/error.h"
#include "memshell/discretisation/loop_basis.h"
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
  const Eigen::Index np = params.rows();
  eb.values.resize(static_cast<Eigen::Index>(patch.controls.size()), 6 * np);
  Eigen::MatrixXd out;
  for (Eigen::Index q = 0; q < np; ++q) {
    loop_basis(patch.valence, params(q, 0), params(q, 1), out);
    eb.values.middleCols(6 * q, 6) = out;
  }
  return eb;
}

std::vector<ElementBasis> build_element_bases(const ControlMesh& control,
                                              const std::vector<Patch>& patches,
                                              const TriangleRule& rule,
                                              const RingQuadrature& rings) {
  // The basis values depend only on the valence of v0 (the parameters are the same for
  // every face of that valence), so each valence is evaluated once: exact evaluation at an
  // extraordinary vertex costs a subdivide-until-regular recursion per point.
  std::map<int, ElementBasis> by_valence;
  std::vector<ElementBasis> out;
  out.reserve(patches.size());
  for (const Patch& p : patches) {
    auto it = by_valence.find(p.valence);
    if (it == by_valence.end()) {
      const TriangleRule r = ring_rule(rule, rings.depth_for(p.valence, rule.degree));
      Eigen::MatrixX2d params(r.size(), 2);
      for (int q = 0; q < r.size(); ++q) params.row(q) = r.points[q].transpose();
      it = by_valence.emplace(p.valence, evaluate_patch(p, params, r.weights)).first;
    }
    ElementBasis eb = it->second;
    eb.controls = p.controls;
    eb.face = p.face;
    out.push_back(std::move(eb));
  }
  return out;
}

std::vector<ElementBasis> build_boundary_bases(const ControlMesh& control,
                                               const Connectivity& conn,
                                               const std::vector<Patch>& patches,
                                               const LineRule& rule) {
  std::map<std::pair<int, int>, ElementBasis> cache;  // (valence, local edge)
  std::vector<ElementBasis> out;
  for (const Patch& p : patches) {
    for (int k = 0; k < 3; ++k) {
      // Local edge k of the rotated face runs from corner k to corner k+1.
      const HalfedgeId h = Connectivity::halfedge(p.face, (p.rotation + k) % 3);
      const HalfedgeId ht = conn.twin(h);
      if (ht.valid() && control.integrated[Connectivity::face(ht)]) continue;
      const Eigen::Vector2d a = corner_parameter(k), b = corner_parameter((k + 1) % 3);
      Eigen::MatrixX2d params(rule.size(), 2);
      for (int q = 0; q < rule.size(); ++q) {
        params.row(q) = ((1.0 - rule.points[q]) * a + rule.points[q] * b).transpose();
      }
      auto it = cache.find({p.valence, k});
      if (it == cache.end()) {
        it = cache.emplace(std::make_pair(p.valence, k), evaluate_patch(p, params, rule.weights)).first;
      }
      ElementBasis eb = it->second;
      eb.controls = p.controls;
      eb.face = p.face;
      // The face is counter-clockwise, so walking its edges in order keeps it on the left.
      eb.edge_direction = b - a;
      out.push_back(std::move(eb));
    }
  }
  return out;
}

}  // namespace memshell::discretisation
