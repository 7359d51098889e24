#include "memshell/mesh/io/geodesic_distance.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

#include <limits>
#include <memory>
#include <string>

#include "memshell/core/error.h"

namespace memshell::mesh::io {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, SurfaceMesh>;
using ShortestPath = CGAL::Surface_mesh_shortest_path<Traits>;
using Primitive = CGAL::AABB_face_graph_triangle_primitive<SurfaceMesh>;
using AabbTraits = CGAL::AABB_traits<Kernel, Primitive>;
using AabbTree = CGAL::AABB_tree<AabbTraits>;

Kernel::Point_3 point(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

struct GeodesicDistance::Impl {
  SurfaceMesh mesh;
  std::unique_ptr<ShortestPath> paths;
  AabbTree tree;
};

GeodesicDistance::GeodesicDistance(const TriangleMesh& mesh, const Eigen::Vector3d& source)
    : impl_(std::make_unique<Impl>()) {
  if (mesh.face_count() == 0) throw MeshError("geodesic distance on a mesh without faces", mesh.source);
  SurfaceMesh& sm = impl_->mesh;
  std::vector<SurfaceMesh::Vertex_index> v;
  v.reserve(mesh.vertex_count());
  for (const Eigen::Vector3d& p : mesh.positions) v.push_back(sm.add_vertex(point(p)));
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const Face& t = mesh.faces.raw()[f];
    if (sm.add_face(v[t[0].index()], v[t[1].index()], v[t[2].index()]) == SurfaceMesh::null_face())
      throw MeshError("face " + std::to_string(f) + " makes the mesh non-manifold (geodesic distance)",
                      mesh.source);
  }
  impl_->paths = std::make_unique<ShortestPath>(sm);
  impl_->paths->build_aabb_tree(impl_->tree);
  impl_->paths->add_source_point(impl_->paths->locate(point(source), impl_->tree));
  impl_->paths->build_sequence_tree();
}

GeodesicDistance::~GeodesicDistance() = default;
GeodesicDistance::GeodesicDistance(GeodesicDistance&&) noexcept = default;
GeodesicDistance& GeodesicDistance::operator=(GeodesicDistance&&) noexcept = default;

std::vector<double> GeodesicDistance::operator()(const std::vector<Eigen::Vector3d>& queries) const {
  std::vector<double> d;
  d.reserve(queries.size());
  for (const Eigen::Vector3d& q : queries) {
    const auto loc = impl_->paths->locate(point(q), impl_->tree);
    const auto r = impl_->paths->shortest_distance_to_source_points(loc.first, loc.second);
    d.push_back(r.first >= 0.0 ? r.first : std::numeric_limits<double>::infinity());
  }
  return d;
}

}  // namespace memshell::mesh::io
