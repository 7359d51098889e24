#include "memshell/mesh/io/self_intersections.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <sstream>
#include <utility>

#include "memshell/core/error.h"

namespace memshell::mesh::io {

namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point3 = Kernel::Point_3;
using Triangle3 = Kernel::Triangle_3;
using SurfaceMesh = CGAL::Surface_mesh<Point3>;

Eigen::Vector3d to_eigen(const Point3& p) { return {p.x(), p.y(), p.z()}; }

Triangle3 triangle(const TriangleMesh& mesh, FaceId f) {
  const Face& t = mesh.faces[f];
  auto p = [&](int k) {
    const Eigen::Vector3d& x = mesh.positions[t[k]];
    return Point3(x.x(), x.y(), x.z());
  };
  return {p(0), p(1), p(2)};
}

/// Centroid of the intersection of two triangles known to intersect. The intersection
/// of a pair with a common vertex or edge contains that vertex or edge as well; the
/// centroid then lies between it and the part that crosses.
Eigen::Vector3d intersection_point(const Triangle3& a, const Triangle3& b) {
  const auto result = CGAL::intersection(a, b);
  if (!result) {
    // Only coplanar touching that the exact predicate saw and the inexact construction
    // lost: the centroid of the two centroids is a point near the contact.
    return 0.5 * (to_eigen(CGAL::centroid(a)) + to_eigen(CGAL::centroid(b)));
  }
  // CGAL 5.5 returns a boost::variant (std::variant from CGAL 6 on).
  if (const Point3* p = boost::get<Point3>(&*result)) return to_eigen(*p);
  if (const auto* seg = boost::get<Kernel::Segment_3>(&*result))
    return 0.5 * (to_eigen(seg->source()) + to_eigen(seg->target()));
  if (const Triangle3* t = boost::get<Triangle3>(&*result)) return to_eigen(CGAL::centroid(*t));
  const auto& polygon = boost::get<std::vector<Point3>>(*result);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Point3& p : polygon) c += to_eigen(p);
  return polygon.empty() ? c : Eigen::Vector3d(c / static_cast<double>(polygon.size()));
}

}  // namespace

SelfIntersections find_self_intersections(const TriangleMesh& mesh, std::size_t max_listed) {
  SelfIntersections found;
  if (mesh.face_count() == 0) return found;
  std::vector<Point3> points;
  points.reserve(mesh.vertex_count());
  for (const auto& p : mesh.positions) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<std::array<std::size_t, 3>> polygons;
  polygons.reserve(mesh.face_count());
  for (const auto& f : mesh.faces) polygons.push_back({f[0].index(), f[1].index(), f[2].index()});
  if (!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    throw MeshError("self-intersection test needs a manifold, consistently oriented mesh",
                    mesh.source);
  }
  // Converted face by face, face index i of sm is face i of the mesh.
  SurfaceMesh sm;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, sm);
  std::vector<std::pair<SurfaceMesh::Face_index, SurfaceMesh::Face_index>> hits;
  PMP::self_intersections(faces(sm), sm, std::back_inserter(hits));
  std::vector<std::pair<FaceId, FaceId>> pairs;
  pairs.reserve(hits.size());
  for (const auto& [f, g] : hits) {
    const FaceId a = mesh.face(f.idx()), b = mesh.face(g.idx());
    pairs.emplace_back(std::min(a, b), std::max(a, b));
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  found.count = pairs.size();
  for (std::size_t i = 0; i < pairs.size() && i < max_listed; ++i) {
    const auto [a, b] = pairs[i];
    found.pairs.push_back({a, b, intersection_point(triangle(mesh, a), triangle(mesh, b))});
  }
  return found;
}

std::vector<MeshProblem> self_intersection_problems(const SelfIntersections& found,
                                                    ProblemAction action) {
  if (found.count == 0) return {};
  MeshProblem p;
  p.kind = "self_intersection";
  p.element_type = "face_pair";
  p.action = action;
  p.count = found.count;
  for (const SelfIntersection& s : found.pairs)
    p.elements.push_back({s.first.value, s.second.value});
  std::ostringstream os;
  if (!found.pairs.empty()) {
    const SelfIntersection& s = found.pairs.front();
    os << "faces " << s.first.value << " and " << s.second.value << " intersect at "
       << format_point(s.position);
  }
  if (found.count > 1) {
    os << (found.pairs.empty() ? "" : "; ") << found.count << " intersecting face pairs";
  }
  p.message = os.str();
  return {std::move(p)};
}

}  // namespace memshell::mesh::io
