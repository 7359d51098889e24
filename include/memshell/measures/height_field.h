#pragma once
// A surface seen as a height field z(x, y) over the plane z = 0: the triangles of a mesh
// (e.g. the refined limit-surface mesh of LoopSurface::limit_mesh) projected onto the xy
// plane, bucketed in a uniform grid, and interpolated linearly inside each triangle. Used
// by the footprint and rim-asymmetry measures of nearly flat patches (annuli, disks), whose
// deformed surface stays a graph over the plane (slopes below 90 degrees).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/triangle_mesh.h"

namespace memshell::measures {

class HeightField {
 public:
  /// @param[in] mesh  triangle mesh (nm); triangles whose projection has (near) zero area
  ///                  are skipped. Where projections overlap (a fold), the first triangle
  ///                  found answers.
  explicit HeightField(const mesh::TriangleMesh& mesh);

  /// z (nm) of the surface above (x, y), or nothing outside the projected mesh.
  std::optional<double> height(double x, double y) const;

 private:
  struct Tri {
    Eigen::Vector2d a, b, c;  // projected corners
    Eigen::Vector3d z;        // heights at a, b, c
  };
  std::vector<Tri> tris_;
  Eigen::Vector2d lo_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> cells_;  // triangle indices per grid cell
};

}  // namespace memshell::measures
