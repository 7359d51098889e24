// Halfedge connectivity from a face list. Halfedge 3f+k runs faces[f][k] -> faces[f][k+1].
// Edges are found by sorting the halfedges by their unordered vertex pair; every check
// (index range, degenerate face, non-manifold edge, orientation, non-manifold vertex)
// throws MeshError naming the element, so that a broken import never reaches the
// discretisation (Loop patches assume a manifold, consistently oriented control mesh).

#include "memshell/mesh/connectivity.h"

#include <algorithm>
#include <sstream>
#include <string>
#include <tuple>

#include "memshell/core/error.h"

namespace memshell::mesh {

namespace {

std::string edge_name(VertexId a, VertexId b) {
  std::ostringstream os;
  os << "edge (" << std::min(a, b).value << ", " << std::max(a, b).value << ")";
  return os.str();
}

std::string vertex_name(VertexId v) { return "vertex " + std::to_string(v.value); }

/// Index range and degenerate (repeated-vertex) faces first: everything in the
/// constructor relies on them.
void check_face_indices(const TriangleMesh& mesh) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nf = mesh.face_count();
  const std::string& file = mesh.source;
  for (std::size_t f = 0; f < nf; ++f) {
    const Face& face = mesh.faces[mesh.face(f)];
    for (int k = 0; k < 3; ++k) {
      if (!face[k].valid() || face[k].index() >= nv) {
        throw MeshError("vertex index " + std::to_string(face[k].value) + " out of range (" +
                            std::to_string(nv) + " vertices)",
                        file, "face " + std::to_string(f));
      }
    }
    if (face[0] == face[1] || face[1] == face[2] || face[2] == face[0]) {
      throw MeshError("face repeats a vertex (" + std::to_string(face[0].value) + ", " +
                          std::to_string(face[1].value) + ", " + std::to_string(face[2].value) +
                          ")",
                      file, "face " + std::to_string(f));
    }
  }
}

}  // namespace

Connectivity::Connectivity(const TriangleMesh& mesh) : mesh_(&mesh) {
  const std::size_t nv = mesh.vertex_count();
  const std::size_t nf = mesh.face_count();
  const std::size_t nh = 3 * nf;
  const std::string& file = mesh.source;

  check_face_indices(mesh);

  // Sort halfedges by (min vertex, max vertex) to group the halfedges of each edge.
  struct Key {
    std::int32_t lo, hi, h;
  };
  std::vector<Key> keys;
  keys.reserve(nh);
  for (std::size_t h = 0; h < nh; ++h) {
    const HalfedgeId hid(static_cast<std::int32_t>(h));
    const VertexId a = tail(hid), b = head(hid);
    keys.push_back({std::min(a, b).value, std::max(a, b).value, hid.value});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& x, const Key& y) {
    return std::tie(x.lo, x.hi, x.h) < std::tie(y.lo, y.hi, y.h);
  });

  twin_.assign(nh, HalfedgeId());
  halfedge_edge_.assign(nh, EdgeId());
  edge_halfedge_.clear();
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    while (j < keys.size() && keys[j].lo == keys[i].lo && keys[j].hi == keys[i].hi) ++j;
    const VertexId lo(keys[i].lo), hi(keys[i].hi);
    const std::size_t count = j - i;
    if (count > 2) {
      std::ostringstream os;
      os << "non-manifold edge shared by " << count << " faces (";
      for (std::size_t m = i; m < j; ++m) os << (m > i ? ", " : "") << keys[m].h / 3;
      os << ")";
      throw MeshError(os.str(), file, edge_name(lo, hi));
    }
    const EdgeId e(static_cast<std::int32_t>(edge_halfedge_.size()));
    const HalfedgeId h0(keys[i].h);
    edge_halfedge_.push_back(h0);
    halfedge_edge_[h0.index()] = e;
    if (count == 2) {
      const HalfedgeId h1(keys[i + 1].h);
      if (tail(h0) == tail(h1)) {
        std::ostringstream os;
        os << "inconsistently oriented faces " << face(h0).value << " and " << face(h1).value
           << " traverse the edge in the same direction";
        throw MeshError(os.str(), file, edge_name(lo, hi));
      }
      twin_[h0.index()] = h1;
      twin_[h1.index()] = h0;
      halfedge_edge_[h1.index()] = e;
    }
    i = j;
  }

  // One outgoing halfedge per vertex, preferring a boundary one (no twin) so that
  // counter-clockwise walks from it cover the whole fan of a boundary vertex.
  vertex_halfedge_.assign(nv, HalfedgeId());
  std::vector<int> outgoing_count(nv, 0);
  std::vector<int> boundary_out_count(nv, 0);
  for (std::size_t h = 0; h < nh; ++h) {
    const HalfedgeId hid(static_cast<std::int32_t>(h));
    const std::size_t v = tail(hid).index();
    ++outgoing_count[v];
    const bool boundary = !twin_[h].valid();
    if (boundary) ++boundary_out_count[v];
    if (!vertex_halfedge_[v].valid() || boundary) vertex_halfedge_[v] = hid;
  }

  // Vertex manifoldness: one fan through all outgoing halfedges. A boundary vertex with
  // two boundary outgoing halfedges is a bow-tie (two fans touching at the vertex).
  for (std::size_t v = 0; v < nv; ++v) {
    if (!vertex_halfedge_[v].valid()) continue;
    const VertexId vid(static_cast<std::int32_t>(v));
    int visited = 0;
    HalfedgeId h = vertex_halfedge_[v];
    const HalfedgeId start = h;
    do {
      ++visited;
      h = twin_[prev(h).index()];
    } while (h.valid() && h != start && visited <= outgoing_count[v]);
    if (visited != outgoing_count[v] || boundary_out_count[v] > 1) {
      throw MeshError("non-manifold vertex: its " + std::to_string(outgoing_count[v]) +
                          " faces do not form a single fan",
                      file, vertex_name(vid));
    }
  }

  // Boundary loops: follow boundary halfedges head to the next boundary outgoing halfedge.
  std::vector<char> seen(nh, 0);
  for (std::size_t h = 0; h < nh; ++h) {
    if (twin_[h].valid() || seen[h]) continue;
    std::vector<VertexId> loop;
    HalfedgeId cur(static_cast<std::int32_t>(h));
    while (!seen[cur.index()]) {
      seen[cur.index()] = 1;
      loop.push_back(tail(cur));
      cur = vertex_halfedge_[head(cur).index()];
      MEMSHELL_ASSERT(!twin_[cur.index()].valid(), "boundary walk left the boundary");
    }
    boundary_loops_.push_back(std::move(loop));
  }
}

VertexId Connectivity::tail(HalfedgeId h) const { return mesh_->faces[face(h)][local_index(h)]; }

VertexId Connectivity::head(HalfedgeId h) const {
  return mesh_->faces[face(h)][(local_index(h) + 1) % 3];
}

bool Connectivity::is_boundary_vertex(VertexId v) const {
  const HalfedgeId h = vertex_halfedge_[v.index()];
  return h.valid() && !twin(h).valid();
}

std::vector<HalfedgeId> Connectivity::outgoing(VertexId v) const {
  std::vector<HalfedgeId> out;
  const HalfedgeId start = vertex_halfedge_[v.index()];
  if (!start.valid()) return out;
  // Counter-clockwise rotation about v: the halfedge entering v in the same face, reversed.
  HalfedgeId h = start;
  do {
    out.push_back(h);
    h = twin(prev(h));
  } while (h.valid() && h != start);
  return out;
}

std::vector<VertexId> Connectivity::one_ring(VertexId v) const {
  std::vector<VertexId> ring;
  const std::vector<HalfedgeId> out = outgoing(v);
  ring.reserve(out.size() + 1);
  for (HalfedgeId h : out) ring.push_back(head(h));
  // A boundary fan has one more neighbour than outgoing halfedges: the tail of the
  // boundary edge entering v.
  if (!out.empty() && is_boundary_vertex(v)) ring.push_back(tail(prev(out.back())));
  return ring;
}

std::vector<FaceId> Connectivity::faces_around(VertexId v) const {
  std::vector<FaceId> faces;
  for (HalfedgeId h : outgoing(v)) faces.push_back(face(h));
  return faces;
}

int Connectivity::valence(VertexId v) const {
  const HalfedgeId start = vertex_halfedge_[v.index()];
  if (!start.valid()) return 0;
  int n = 0;
  HalfedgeId h = start;
  do {
    ++n;
    h = twin(prev(h));
  } while (h.valid() && h != start);
  return is_boundary_vertex(v) ? n + 1 : n;
}

HalfedgeId Connectivity::find_halfedge(VertexId a, VertexId b) const {
  for (HalfedgeId h : outgoing(a)) {
    if (head(h) == b) return h;
  }
  return HalfedgeId();
}

}  // namespace memshell::mesh
