// Edge flips on the face list. The halfedge a->b of face f = (a, b, c) and its twin in
// g = (b, a, d) become f = (c, a, d), g = (d, b, c): the quad a-d-b-c keeps its
// counter-clockwise boundary, so orientation is preserved. Connectivity is rebuilt per
// round; within a round each face takes part in at most one flip, so the stale
// connectivity stays valid for every other face.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include <Eigen/Geometry>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/edge_flips.h"
#include "memshell/mesh/generators.h"

namespace memshell::mesh {

namespace {

double angle_at(const Eigen::Vector3d& apex, const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const Eigen::Vector3d u = p - apex, v = q - apex;
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

double min_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
}

Eigen::Vector3d normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& c) {
  return (b - a).cross(c - a);
}

// The quad around interior halfedge h: f = (a, b, c), g = (b, a, d).
struct Quad {
  FaceId f, g;
  VertexId a, b, c, d;
};

Quad quad_of(const Connectivity& conn, HalfedgeId h) {
  const HalfedgeId t = conn.twin(h);
  return {Connectivity::face(h),
          Connectivity::face(t),
          conn.tail(h),
          conn.head(h),
          conn.head(Connectivity::next(h)),
          conn.head(Connectivity::next(t))};
}

// Flips edge a-b of quad q to c-d and records it: both faces are used this round, the
// valences change (a, b lose an edge; c, d gain one) and c-d is a created edge.
void flip(TriangleMesh& mesh, const Quad& q, std::vector<char>& used, std::vector<int>& valence,
          std::set<std::pair<int, int>>& created) {
  mesh.faces[q.f] = {q.c, q.a, q.d};
  mesh.faces[q.g] = {q.d, q.b, q.c};
  used[q.f.index()] = used[q.g.index()] = 1;
  --valence[q.a.index()];
  --valence[q.b.index()];
  ++valence[q.c.index()];
  ++valence[q.d.index()];
  created.insert(std::minmax(q.c.value, q.d.value));
}

// Topological admissibility: new edge c-d absent (before and among this round's flips),
// a and b keep valence >= min_valence.
bool topologically_ok(const Connectivity& conn, const Quad& q, const std::vector<int>& valence,
                      const std::set<std::pair<int, int>>& created, int min_valence) {
  if (q.c == q.d) return false;
  if (valence[q.a.index()] - 1 < min_valence || valence[q.b.index()] - 1 < min_valence)
    return false;
  if (conn.find_halfedge(q.c, q.d).valid() || conn.find_halfedge(q.d, q.c).valid()) return false;
  return !created.count(std::minmax(q.c.value, q.d.value));
}

}  // namespace

int delaunay_flips(TriangleMesh& mesh, int max_rounds, bool keep_boundary_stars) {
  int total = 0;
  for (int round = 0; round < max_rounds; ++round) {
    const Connectivity conn(mesh);
    std::vector<int> valence(mesh.vertex_count());
    for (std::size_t v = 0; v < valence.size(); ++v) valence[v] = conn.valence(mesh.vertex(v));
    std::vector<char> used(mesh.face_count(), 0);
    std::set<std::pair<int, int>> created;
    int flips = 0;
    for (std::size_t e = 0; e < conn.edge_count(); ++e) {
      const EdgeId eid(static_cast<std::int32_t>(e));
      if (conn.is_boundary_edge(eid)) continue;
      const Quad q = quad_of(conn, conn.edge_halfedge(eid));
      if (used[q.f.index()] || used[q.g.index()]) continue;
      const auto& x = mesh.positions;
      const double opposite = angle_at(x[q.c], x[q.a], x[q.b]) + angle_at(x[q.d], x[q.b], x[q.a]);
      if (opposite <= std::numbers::pi + 1e-10) continue;
      if (!topologically_ok(conn, q, valence, created, 3)) continue;
      if (keep_boundary_stars && (conn.is_boundary_vertex(q.a) || conn.is_boundary_vertex(q.b) ||
                                  conn.is_boundary_vertex(q.c) || conn.is_boundary_vertex(q.d)))
        continue;
      flip(mesh, q, used, valence, created);
      ++flips;
    }
    total += flips;
    if (flips == 0) break;
  }
  return total;
}

int random_edge_flips(TriangleMesh& mesh, double fraction, std::uint64_t seed) {
  if (!(fraction >= 0 && fraction <= 1))
    throw InputError("random_edge_flips: fraction must be in [0, 1]");
  const Connectivity conn(mesh);
  std::vector<EdgeId> interior;
  for (std::size_t e = 0; e < conn.edge_count(); ++e) {
    const EdgeId eid(static_cast<std::int32_t>(e));
    if (!conn.is_boundary_edge(eid)) interior.push_back(eid);
  }
  std::mt19937_64 rng(seed);
  std::shuffle(interior.begin(), interior.end(), rng);
  interior.resize(static_cast<std::size_t>(std::lround(fraction * interior.size())));

  std::vector<int> valence(mesh.vertex_count());
  for (std::size_t v = 0; v < valence.size(); ++v) valence[v] = conn.valence(mesh.vertex(v));
  std::vector<char> used(mesh.face_count(), 0);
  std::set<std::pair<int, int>> created;
  const double min_new_angle = 20.0 * std::numbers::pi / 180.0;
  const double max_dihedral_cos = std::cos(30.0 * std::numbers::pi / 180.0);
  int flips = 0;
  for (EdgeId e : interior) {
    const Quad q = quad_of(conn, conn.edge_halfedge(e));
    if (used[q.f.index()] || used[q.g.index()]) continue;
    if (!topologically_ok(conn, q, valence, created, 4)) continue;
    const auto& x = mesh.positions;
    const Eigen::Vector3d n_old =
        normal(x[q.a], x[q.b], x[q.c]).normalized() + normal(x[q.b], x[q.a], x[q.d]).normalized();
    const Eigen::Vector3d n1 = normal(x[q.c], x[q.a], x[q.d]).normalized();
    const Eigen::Vector3d n2 = normal(x[q.d], x[q.b], x[q.c]).normalized();
    // No fold (new normals agree with each other and with the old ones), no slivers.
    if (n1.dot(n2) < max_dihedral_cos || n1.dot(n_old) <= 0 || n2.dot(n_old) <= 0) continue;
    if (min_angle(x[q.c], x[q.a], x[q.d]) < min_new_angle ||
        min_angle(x[q.d], x[q.b], x[q.c]) < min_new_angle)
      continue;
    flip(mesh, q, used, valence, created);
    ++flips;
  }
  if (flips > 0) mesh.source += " + random_edge_flips(" + std::to_string(flips) + ")";
  return flips;
}

}  // namespace memshell::mesh
