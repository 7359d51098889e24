#include "memshell/scene/region_selector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "memshell/core/error.h"

namespace memshell::scene {

namespace {
[[noreturn]] void fail(const RegionSelector& s, const std::string& message) {
  throw InputError(message, s.file, s.key, s.line);
}
}  // namespace

int select_loop(const mesh::TriangleMesh& mesh,
                const std::vector<std::vector<mesh::VertexId>>& loops, const RegionSelector& s) {
  using K = RegionSelector::Kind;
  MEMSHELL_ASSERT(s.selects_loop(), "select_loop on a non-loop selector");
  if (loops.empty())
    fail(s,
         "the mesh has no boundary loops (it is closed), so " + s.describe() + " does not exist");
  if (s.kind == K::loop_index) {
    if (s.loop_index < 0 || s.loop_index >= static_cast<int>(loops.size()))
      fail(s, "boundary loop " + std::to_string(s.loop_index) + " does not exist (the mesh has " +
                  std::to_string(loops.size()) + " loop(s), numbered from 0)");
    return s.loop_index;
  }
  if (s.kind == K::loop_name) {
    std::string names;
    for (const auto& [name, v] : mesh.named_loops) {
      names += (names.empty() ? "\"" : ", \"") + name + "\"";
      if (name != s.name) continue;
      for (std::size_t i = 0; i < loops.size(); ++i)
        if (std::find(loops[i].begin(), loops[i].end(), v) != loops[i].end())
          return static_cast<int>(i);
    }
    fail(s, "no boundary loop is named \"" + s.name + "\" (named loops: " +
                (names.empty() ? std::string("none; use an index") : names) + ")");
  }
  // nearest_loop
  double best = std::numeric_limits<double>::infinity();
  int best_loop = -1;
  for (std::size_t i = 0; i < loops.size(); ++i)
    for (auto v : loops[i]) {
      const double d = (mesh.positions[v] - s.point).squaredNorm();
      if (d < best) {
        best = d;
        best_loop = static_cast<int>(i);
      }
    }
  return best_loop;
}

std::vector<mesh::VertexId> select_vertices(const mesh::TriangleMesh& mesh,
                                            const std::vector<std::vector<mesh::VertexId>>& loops,
                                            const RegionSelector& s) {
  using K = RegionSelector::Kind;
  std::vector<mesh::VertexId> out;
  if (s.selects_loop()) {
    out = loops[static_cast<std::size_t>(select_loop(mesh, loops, s))];
  } else if (s.kind == K::group) {
    auto it = std::find(mesh.group_names.begin(), mesh.group_names.end(), s.name);
    if (it == mesh.group_names.end()) {
      std::string names;
      for (const auto& n : mesh.group_names) names += (names.empty() ? "\"" : ", \"") + n + "\"";
      fail(s, "the mesh has no group \"" + s.name +
                  "\" (groups: " + (names.empty() ? std::string("none") : names) + ")");
    }
    const int g = static_cast<int>(it - mesh.group_names.begin());
    std::set<mesh::VertexId> vs;
    for (std::size_t f = 0; f < mesh.face_group.size(); ++f)
      if (mesh.face_group[mesh.face(f)] == g)
        for (auto v : mesh.faces[mesh.face(f)]) vs.insert(v);
    out.assign(vs.begin(), vs.end());
  } else if (s.kind == K::nearest_vertex) {
    double best = std::numeric_limits<double>::infinity();
    mesh::VertexId best_v;
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
      const double d = (mesh.positions[mesh.vertex(i)] - s.point).squaredNorm();
      if (d < best) {
        best = d;
        best_v = mesh.vertex(i);
      }
    }
    if (best_v.valid()) out.push_back(best_v);
  } else {
    for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
      if (region_contains(s, mesh.positions[mesh.vertex(i)])) out.push_back(mesh.vertex(i));
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty()) fail(s, s.describe() + " selects no vertex of the mesh");
  return out;
}

std::vector<mesh::FaceId> select_faces(const mesh::TriangleMesh& mesh,
                                       const std::vector<std::vector<mesh::VertexId>>& loops,
                                       const RegionSelector& s) {
  using K = RegionSelector::Kind;
  std::vector<mesh::FaceId> out;
  if (s.kind == K::group) {
    select_vertices(mesh, loops, s);  // validates the group name
    const int g =
        static_cast<int>(std::find(mesh.group_names.begin(), mesh.group_names.end(), s.name) -
                         mesh.group_names.begin());
    for (std::size_t f = 0; f < mesh.face_group.size(); ++f)
      if (mesh.face_group[mesh.face(f)] == g) out.push_back(mesh.face(f));
  } else {
    const auto vs = select_vertices(mesh, loops, s);
    std::vector<char> mark(mesh.vertex_count(), 0);
    for (auto v : vs) mark[v.index()] = 1;
    // A loop is a curve: take the faces with an edge on it (two corners on the loop);
    // a region: the faces lying entirely inside it.
    const int need = s.selects_loop() ? 2 : 3;
    for (std::size_t f = 0; f < mesh.face_count(); ++f) {
      int n = 0;
      for (auto v : mesh.faces[mesh.face(f)]) n += mark[v.index()];
      if (n >= need) out.push_back(mesh.face(f));
    }
  }
  if (out.empty()) fail(s, s.describe() + " selects no face of the mesh");
  return out;
}

}  // namespace memshell::scene
