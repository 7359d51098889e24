#pragma once
// Geodesic distances on a triangle mesh from one source point: the exact polyhedral
// geodesics of CGAL's Surface_mesh_shortest_path (Xin & Wang 2009, an exact
// "window propagation" algorithm; CGAL manual, "Triangulated Surface Mesh Shortest Paths").
// On a refined display mesh of a smooth limit surface the polyhedral distance converges to
// the smooth geodesic distance as the mesh is refined (measured in
// tests/scene/coat_coordinate_test.cpp). Why not our own Dijkstra on edges: graph distances
// overestimate by up to ~8 % on any triangulation (they follow edges) and do not converge
// under refinement; fast marching and the heat method are first-order approximations.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::mesh::io {

/// The distance field of one source point; the propagation is done once in the constructor
/// and each query is then a point location plus a lookup.
class GeodesicDistance {
 public:
  /// @param[in] mesh    manifold triangle mesh (nm); its source names it in errors
  /// @param[in] source  a point (nm); distances are measured from the mesh point nearest to it
  GeodesicDistance(const TriangleMesh& mesh, const Eigen::Vector3d& source);
  ~GeodesicDistance();
  GeodesicDistance(GeodesicDistance&&) noexcept;
  GeodesicDistance& operator=(GeodesicDistance&&) noexcept;

  /// @param[in] queries  points (nm); each is first moved to the nearest point of the mesh
  /// @return distance (nm) to each query point, in order; +infinity on a component that the
  ///         source is not on
  std::vector<double> operator()(const std::vector<Eigen::Vector3d>& queries) const;

 private:
  struct Impl;  // CGAL types stay in the .cpp (CGAL headers compile slowly)
  std::unique_ptr<Impl> impl_;
};

}  // namespace memshell::mesh::io
