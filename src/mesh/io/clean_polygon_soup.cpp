#include "memshell/mesh/io/clean_polygon_soup.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

namespace memshell::mesh::io {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Tri = std::array<std::size_t, 3>;

constexpr double kPi = 3.14159265358979323846;

/// Union-find with path halving (components, vertex fans).
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

/// Collects the elements of one kind of problem, keeping at most max_listed of them.
struct ProblemBuilder {
  MeshProblem p;
  std::ostringstream first;  // sentence about the first element
  ProblemBuilder(std::string kind, std::string type, ProblemAction action) {
    p.kind = std::move(kind);
    p.element_type = std::move(type);
    p.action = action;
  }
  /// Returns true for the first element (the caller then writes `first`).
  bool add(std::vector<std::int64_t> ids) {
    if (p.elements.size() < MeshProblem::max_listed) p.elements.push_back(std::move(ids));
    return p.count++ == 0;
  }
  /// Appends the problem to the report if it has elements; `summary` follows the
  /// first element's sentence when there are several.
  void finish(MeshReport& report, const std::string& summary) {
    if (p.count == 0) return;
    p.message = first.str();
    if (p.count > 1) p.message += " (" + std::to_string(p.count) + " " + summary + ")";
    report.problems.push_back(std::move(p));
  }
};

std::string fmt_deg(double a) {
  std::ostringstream os;
  os.precision(3);
  os << a;
  return os.str();
}

struct Geometry {
  const std::vector<Eigen::Vector3d>& x;
  double area(const Tri& t) const {
    return 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
  }
  double longest_edge_sq(const Tri& t) const {
    double m = 0;
    for (int k = 0; k < 3; ++k) m = std::max(m, (x[t[(k + 1) % 3]] - x[t[k]]).squaredNorm());
    return m;
  }
  /// Smallest interior angle in degrees.
  double min_angle_deg(const Tri& t) const {
    double m = 180.0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d u = x[t[(k + 1) % 3]] - x[t[k]];
      const Eigen::Vector3d v = x[t[(k + 2) % 3]] - x[t[k]];
      m = std::min(m, std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi);
    }
    return m;
  }
  double signed_volume6(const Tri& t) const { return x[t[0]].dot(x[t[1]].cross(x[t[2]])); }
};

/// One side of an edge: triangle t, traversed from lower to higher vertex id or not.
struct EdgeUse {
  std::uint64_t key;
  std::size_t tri;
  bool forward;
};

std::uint64_t edge_key(std::size_t a, std::size_t b) {
  return (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
         static_cast<std::uint64_t>(std::max(a, b));
}

/// Edge uses sorted by key: each run of equal keys is one edge.
std::vector<EdgeUse> sorted_edge_uses(const std::vector<Tri>& tris) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = tris[t][k], b = tris[t][(k + 1) % 3];
      uses.push_back({edge_key(a, b), t, a < b});
    }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& l, const EdgeUse& r) {
    return l.key != r.key ? l.key < r.key : l.tri < r.tri;
  });
  return uses;
}

template <class F>
void for_each_edge(const std::vector<EdgeUse>& uses, F&& f) {
  for (std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while (j < uses.size() && uses[j].key == uses[i].key) ++j;
    f(i, j);
    i = j;
  }
}

std::size_t key_lo(std::uint64_t k) { return static_cast<std::size_t>(k >> 32); }
std::size_t key_hi(std::uint64_t k) { return static_cast<std::size_t>(k & 0xffffffffu); }

/// The soup as the cleaning passes carry it: welded points, triangles with the file's face
/// of each, and the sorted edge uses.
struct Work {
  std::vector<Point3> cgal_points;
  std::vector<Eigen::Vector3d> x;
  std::vector<Tri> tris;
  std::vector<std::size_t> source;
  std::vector<EdgeUse> uses;
};

/// 1. Indices and coordinates: nothing else is meaningful if these are broken. False if
/// the soup is rejected.
bool check_indices(const PolygonSoup& soup, MeshReport& report) {
  const std::size_t n_in = soup.points.size();
  {
    ProblemBuilder range("index_out_of_range", "face", ProblemAction::rejected);
    for (std::size_t f = 0; f < soup.polygons.size(); ++f)
      for (const std::int64_t i : soup.polygons[f])
        if (i < 0 || static_cast<std::size_t>(i) >= n_in) {
          if (range.add({static_cast<std::int64_t>(f)}))
            range.first << "face " << f << " references vertex " << i << ", but there are only "
                        << n_in << " vertices";
          break;
        }
    range.finish(report, "faces with out-of-range vertex indices");
    ProblemBuilder nan("nan_coordinate", "vertex", ProblemAction::rejected);
    for (std::size_t v = 0; v < n_in; ++v)
      if (!soup.points[v].allFinite())
        if (nan.add({static_cast<std::int64_t>(v)}))
          nan.first << "vertex " << v << " has a non-finite coordinate "
                    << format_point(soup.points[v]);
    nan.finish(report, "vertices with NaN or infinite coordinates");
    if (report.has_rejections()) return false;
  }
  if (n_in >= (std::size_t(1) << 31)) {
    MeshProblem p{"index_out_of_range",   "vertex", {}, 1, "more than 2^31 vertices",
                  ProblemAction::rejected};
    report.problems.push_back(p);
    return false;
  }

  return true;
}

/// 3. Triangulate and find degenerate triangles. w.source[t] = the file's face of
/// triangle t.
void triangulate(const std::vector<std::vector<std::size_t>>& polys, const CleanOptions& options,
                 Work& w, MeshReport& report) {
  const std::vector<Eigen::Vector3d>& x = w.x;
  const Geometry geo{x};
  std::vector<Tri>& tris = w.tris;
  std::vector<std::size_t>& source = w.source;
  ProblemBuilder triangulated("polygon_triangulated", "face", ProblemAction::repaired);
  ProblemBuilder degenerate(
      "degenerate_face", "face",
      options.remove_degenerate ? ProblemAction::repaired : ProblemAction::rejected);
  ProblemBuilder needle("near_degenerate_face", "face", ProblemAction::reported);
  for (std::size_t f = 0; f < polys.size(); ++f) {
    const auto& poly = polys[f];
    std::vector<std::size_t> distinct(poly);
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() < 3) {
      if (degenerate.add({static_cast<std::int64_t>(f)})) {
        degenerate.first << "face " << f << " has fewer than 3 distinct corners";
        if (!poly.empty()) degenerate.first << " (zero area at " << format_point(x[poly[0]]) << ")";
      }
      continue;
    }
    if (poly.size() > 3 && triangulated.add({static_cast<std::int64_t>(f)}))
      triangulated.first << "face " << f << " with " << poly.size()
                         << " corners was split into triangles (fan from its first corner)";
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const Tri t{poly[0], poly[k], poly[k + 1]};
      const bool collapsed = t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
      const double l2 = geo.longest_edge_sq(t);
      if (collapsed || geo.area(t) <= options.zero_area_relative * l2) {
        if (degenerate.add({static_cast<std::int64_t>(f)}))
          degenerate.first << "face " << f << " has zero area (corners " << format_point(x[t[0]])
                           << ", " << format_point(x[t[1]]) << ", " << format_point(x[t[2]]) << ")";
        continue;
      }
      const double angle = geo.min_angle_deg(t);
      if (angle < options.near_degenerate_angle_deg && needle.add({static_cast<std::int64_t>(f)}))
        needle.first << "face " << f << " is nearly degenerate: minimum angle " << fmt_deg(angle)
                     << " deg < " << fmt_deg(options.near_degenerate_angle_deg) << " deg at "
                     << format_point(x[t[0]]);
      tris.push_back(t);
      source.push_back(f);
    }
  }
  triangulated.finish(report, "polygons triangulated");
  degenerate.finish(report, options.remove_degenerate
                                ? "degenerate faces removed"
                                : "degenerate faces; `mesh repair` removes them");
  needle.finish(report, "nearly degenerate faces");
}

/// 4. Duplicate faces: same vertex set, whatever the orientation; keep the first.
void remove_duplicate_faces(Work& w, MeshReport& report) {
  std::vector<Tri>& tris = w.tris;
  std::vector<std::size_t>& source = w.source;
  {
    ProblemBuilder dup("duplicate_face", "face", ProblemAction::repaired);
    std::map<Tri, std::size_t> seen;
    std::vector<Tri> kept;
    std::vector<std::size_t> kept_source;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      Tri key = tris[t];
      std::sort(key.begin(), key.end());
      const auto [it, inserted] = seen.emplace(key, t);
      if (!inserted) {
        if (dup.add({static_cast<std::int64_t>(source[t])}))
          dup.first << "face " << source[t] << " duplicates face " << source[it->second]
                    << " (vertices " << key[0] << ", " << key[1] << ", " << key[2] << "); removed";
        continue;
      }
      kept.push_back(tris[t]);
      kept_source.push_back(source[t]);
    }
    dup.finish(report, "duplicate faces removed");
    tris.swap(kept);
    source.swap(kept_source);
  }
}

/// 5. Manifoldness. An edge in more than two faces is non-manifold. A vertex is
///    non-manifold when its faces form several fans: corners (3t + k) of the faces at a
///    vertex are joined across manifold edges, and more than one class remains.
void check_manifold(Work& w, MeshReport& report) {
  const std::vector<Eigen::Vector3d>& x = w.x;
  const std::vector<Tri>& tris = w.tris;
  const std::vector<std::size_t>& source = w.source;
  const auto corner = [&](std::size_t t, std::size_t v) {
    return 3 * t + (tris[t][0] == v ? 0 : tris[t][1] == v ? 1 : 2);
  };
  w.uses = sorted_edge_uses(tris);
  const std::vector<EdgeUse>& uses = w.uses;
  std::vector<char> on_bad_edge(x.size(), 0);
  {
    ProblemBuilder nm_edge("non_manifold_edge", "edge", ProblemAction::rejected);
    DisjointSets fans(3 * tris.size());
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
      const std::size_t a = key_lo(uses[i].key), b = key_hi(uses[i].key);
      if (j - i > 2) {
        on_bad_edge[a] = on_bad_edge[b] = 1;
        if (nm_edge.add({static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)})) {
          nm_edge.first << "edge (" << a << ", " << b << ") from " << format_point(x[a]) << " to "
                        << format_point(x[b]) << " is shared by " << (j - i) << " faces (";
          for (std::size_t u = i; u < j; ++u)
            nm_edge.first << (u > i ? ", " : "") << source[uses[u].tri];
          nm_edge.first << "); a surface edge has at most 2";
        }
      } else if (j - i == 2) {
        const std::size_t t1 = uses[i].tri, t2 = uses[i + 1].tri;
        fans.unite(corner(t1, a), corner(t2, a));
        fans.unite(corner(t1, b), corner(t2, b));
      }
    });
    nm_edge.finish(report, "non-manifold edges");
    std::vector<std::vector<std::size_t>> roots(x.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int k = 0; k < 3; ++k) roots[tris[t][k]].push_back(fans.find(3 * t + k));
    ProblemBuilder nm_vertex("non_manifold_vertex", "vertex", ProblemAction::rejected);
    for (std::size_t v = 0; v < x.size(); ++v) {
      auto& r = roots[v];
      std::sort(r.begin(), r.end());
      const auto fan_count = std::unique(r.begin(), r.end()) - r.begin();
      if (fan_count > 1 && !on_bad_edge[v] && nm_vertex.add({static_cast<std::int64_t>(v)}))
        nm_vertex.first << "vertex " << v << " at " << format_point(x[v]) << " joins " << fan_count
                        << " separate fans of faces (surfaces touching at a point)";
    }
    nm_vertex.finish(report, "non-manifold vertices");
  }
}

/// 6. Orientation: neighbours must traverse their common edge in opposite directions.
/// False if the surface is not orientable.
bool orient_consistently(Work& w, MeshReport& report) {
  const std::vector<Eigen::Vector3d>& x = w.x;
  std::vector<Tri>& tris = w.tris;
  const std::vector<std::size_t>& source = w.source;
  std::vector<EdgeUse>& uses = w.uses;
  const std::vector<Point3>& cgal_points = w.cgal_points;
  {
    ProblemBuilder inconsistent("inconsistent_orientation", "edge", ProblemAction::repaired);
    for_each_edge(uses, [&](std::size_t i, std::size_t j) {
      if (j - i == 2 && uses[i].forward == uses[i + 1].forward) {
        const std::size_t a = key_lo(uses[i].key), b = key_hi(uses[i].key);
        if (inconsistent.add({static_cast<std::int64_t>(a), static_cast<std::int64_t>(b)}))
          inconsistent.first << "faces " << source[uses[i].tri] << " and "
                             << source[uses[i + 1].tri]
                             << " have opposite orientations across edge (" << a << ", " << b
                             << ") at " << format_point(x[a]) << "; faces re-oriented";
      }
    });
    if (inconsistent.p.count > 0) {
      std::vector<Point3> pts = cgal_points;
      std::vector<std::vector<std::size_t>> tp(tris.size());
      for (std::size_t t = 0; t < tris.size(); ++t) tp[t].assign(tris[t].begin(), tris[t].end());
      const bool ok = PMP::orient_polygon_soup(pts, tp);
      if (!ok || pts.size() != cgal_points.size()) {
        MeshProblem p;
        p.kind = "non_orientable";
        p.element_type = "edge";
        p.elements = inconsistent.p.elements;
        p.count = inconsistent.p.count;
        p.message =
            "the surface is not orientable (e.g. a Moebius strip): " + inconsistent.first.str();
        p.message = p.message.substr(0, p.message.rfind("; faces re-oriented"));
        p.action = ProblemAction::rejected;
        report.problems.push_back(std::move(p));
        return false;
      }
      for (std::size_t t = 0; t < tris.size(); ++t) tris[t] = {tp[t][0], tp[t][1], tp[t][2]};
      inconsistent.finish(report, "edges with inconsistently oriented neighbours");
      uses = sorted_edge_uses(tris);
    }
  }
  return true;
}

/// Components (faces joined across edges), closed ones turned outward, several reported.
void orient_components(Work& w, MeshReport& report) {
  const Geometry geo{w.x};
  std::vector<Tri>& tris = w.tris;
  const std::vector<std::size_t>& source = w.source;
  const std::vector<EdgeUse>& uses = w.uses;
  DisjointSets comp(tris.size());
  std::vector<char> tri_on_boundary(tris.size(), 0);
  for_each_edge(uses, [&](std::size_t i, std::size_t j) {
    if (j - i == 2) comp.unite(uses[i].tri, uses[i + 1].tri);
    if (j - i == 1) tri_on_boundary[uses[i].tri] = 1;
  });
  std::map<std::size_t, std::size_t> comp_index;  // root -> component number (by first face)
  std::vector<std::size_t> tri_comp(tris.size());
  for (std::size_t t = 0; t < tris.size(); ++t)
    tri_comp[t] = comp_index.emplace(comp.find(t), comp_index.size()).first->second;
  const std::size_t n_comp = comp_index.size();
  std::vector<char> comp_open(n_comp, 0);
  std::vector<double> comp_volume6(n_comp, 0.0);
  std::vector<std::size_t> comp_faces(n_comp, 0), comp_first(n_comp, 0);
  for (std::size_t t = tris.size(); t-- > 0;) {
    const std::size_t c = tri_comp[t];
    comp_open[c] |= tri_on_boundary[t];
    comp_volume6[c] += geo.signed_volume6(tris[t]);
    ++comp_faces[c];
    comp_first[c] = t;
  }
  // Outward normals on closed components (docs/design.md): each closed component on its own,
  // so that nested vesicles both point outward (orient_to_bound_a_volume would make the
  // inner one point inward, as the boundary of the enclosed solid).
  {
    ProblemBuilder inward("inward_orientation", "face", ProblemAction::repaired);
    std::vector<char> flip(n_comp, 0);
    for (std::size_t c = 0; c < n_comp; ++c)
      if (!comp_open[c] && comp_volume6[c] < 0.0) {
        flip[c] = 1;
        if (inward.add({static_cast<std::int64_t>(source[comp_first[c]])}))
          inward.first << "the closed component containing face " << source[comp_first[c]]
                       << " had inward normals (signed volume " << comp_volume6[c] / 6.0
                       << " nm^3); its faces were flipped to point outward";
      }
    for (std::size_t t = 0; t < tris.size(); ++t)
      if (flip[tri_comp[t]]) std::swap(tris[t][1], tris[t][2]);
    inward.finish(report, "closed components flipped");
  }
  if (n_comp > 1) {
    ProblemBuilder several("components", "face", ProblemAction::reported);
    std::ostringstream sizes;
    for (std::size_t c = 0; c < n_comp; ++c) {
      several.add({static_cast<std::int64_t>(source[comp_first[c]])});
      sizes << (c ? ", " : "") << comp_faces[c];
    }
    several.first << "the mesh has " << n_comp
                  << " connected components (faces per component: " << sizes.str()
                  << "; first face of each listed)";
    several.p.count = 1;  // one observation, not n_comp problems
    several.finish(report, "");
  }
}

/// 7. Isolated vertices (in no remaining face) are dropped; the rest keep their order.
void build_mesh(const PolygonSoup& soup, const Work& w, MeshReport& report, TriangleMesh& m) {
  const std::vector<Eigen::Vector3d>& x = w.x;
  const std::vector<Tri>& tris = w.tris;
  const std::vector<std::size_t>& source = w.source;
  std::vector<std::int64_t> new_index(x.size(), -1);
  for (const Tri& t : tris)
    for (std::size_t v : t) new_index[v] = 0;
  {
    ProblemBuilder isolated("isolated_vertex", "vertex", ProblemAction::repaired);
    std::int64_t next = 0;
    for (std::size_t v = 0; v < x.size(); ++v) {
      if (new_index[v] < 0) {
        if (isolated.add({static_cast<std::int64_t>(v)}))
          isolated.first << "vertex " << v << " at " << format_point(x[v])
                         << " is in no face; removed";
        continue;
      }
      new_index[v] = next++;
    }
    isolated.finish(report, "isolated vertices removed");
    m.source = soup.source;
    m.positions =
        VertexData<Eigen::Vector3d>(static_cast<std::size_t>(next), Eigen::Vector3d::Zero());
    for (std::size_t v = 0; v < x.size(); ++v)
      if (new_index[v] >= 0) m.positions.raw()[new_index[v]] = x[v];
    m.faces = FaceData<Face>(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int k = 0; k < 3; ++k)
        m.faces.raw()[t][k] = VertexId(static_cast<std::int32_t>(new_index[tris[t][k]]));
    if (!soup.polygon_group.empty() && soup.polygon_group.size() == soup.polygons.size()) {
      m.group_names = soup.group_names;
      m.face_group = FaceData<int>(tris.size());
      for (std::size_t t = 0; t < tris.size(); ++t)
        m.face_group.raw()[t] = soup.polygon_group[source[t]];
    }
  }
}

/// 8. Self-intersections (optional: slow on large meshes).
void check_self_intersections(const Work& w, CleanResult& result) {
  MeshReport& report = result.report;
  const std::vector<std::size_t>& source = w.source;
  {
    using SurfaceMesh = CGAL::Surface_mesh<Point3>;
    std::vector<Point3> pts;
    for (const auto& p : result.mesh.positions) pts.emplace_back(p.x(), p.y(), p.z());
    std::vector<std::array<std::size_t, 3>> tp;
    for (const auto& f : result.mesh.faces)
      tp.push_back({f[0].index(), f[1].index(), f[2].index()});
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(pts, tp, sm);
    std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> pairs;
    PMP::self_intersections(faces(sm), sm, std::back_inserter(pairs));
    ProblemBuilder si("self_intersection", "face_pair", ProblemAction::rejected);
    for (const auto& [f, g] : pairs) {
      const std::int64_t a = static_cast<std::int64_t>(source[f.idx()]);
      const std::int64_t b = static_cast<std::int64_t>(source[g.idx()]);
      if (si.add({std::min(a, b), std::max(a, b)})) {
        const Face& fa = result.mesh.faces.raw()[f.idx()];
        si.first << "faces " << std::min(a, b) << " and " << std::max(a, b) << " intersect (near "
                 << format_point(result.mesh.positions[fa[0]]) << ")";
      }
    }
    si.finish(report, "intersecting face pairs");
  }
}

}  // namespace

CleanResult clean_polygon_soup(const PolygonSoup& soup, const CleanOptions& options) {
  CleanResult result;
  MeshReport& report = result.report;
  const std::size_t n_in = soup.points.size();
  if (!check_indices(soup, report)) return result;

  if (soup.ignored_primitives > 0) {
    MeshProblem p;
    p.kind = "ignored_primitives";
    p.element_type = "face";
    p.count = soup.ignored_primitives;
    p.message = std::to_string(soup.ignored_primitives) + " line/point elements were ignored";
    p.action = ProblemAction::repaired;
    report.problems.push_back(std::move(p));
  }

  // 2. Weld coincident points (exact equality, first occurrence keeps its place).
  Work w;
  w.cgal_points.reserve(n_in);
  for (const auto& p : soup.points) w.cgal_points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::vector<std::size_t>> polys(soup.polygons.size());
  for (std::size_t f = 0; f < polys.size(); ++f)
    polys[f].assign(soup.polygons[f].begin(), soup.polygons[f].end());
  result.welded_points = PMP::merge_duplicate_points_in_polygon_soup(w.cgal_points, polys);
  w.x.resize(w.cgal_points.size());
  for (std::size_t v = 0; v < w.x.size(); ++v)
    w.x[v] = Eigen::Vector3d(w.cgal_points[v].x(), w.cgal_points[v].y(), w.cgal_points[v].z());

  triangulate(polys, options, w, report);
  remove_duplicate_faces(w, report);
  check_manifold(w, report);
  if (report.has_rejections()) return result;
  if (!orient_consistently(w, report)) return result;
  orient_components(w, report);
  build_mesh(soup, w, report, result.mesh);

  if (w.tris.empty()) {
    MeshProblem p;
    p.kind = "no_faces";
    p.element_type = "face";
    p.message = "the mesh has no usable faces";
    p.action = ProblemAction::rejected;
    report.problems.push_back(std::move(p));
    return result;
  }
  if (options.check_self_intersections) check_self_intersections(w, result);
  return result;
}

}  // namespace memshell::mesh::io
