#pragma once
// The coordinate s of a coat's spontaneous-curvature profile H0(s) (case.h, H0Field; the
// paper's protein coat with a tanh edge), on the reference configuration:
//  - radius:   s = |X - c|, the Euclidean distance from the centre c;
//  - geodesic: s = the geodesic distance from c (the reference surface point nearest to it)
//              along the reference limit surface, computed exactly on its refined display
//              mesh (mesh/io/geodesic_distance.h);
//  - area:     s = sqrt(A(d)/pi), A(d) the reference area within geodesic distance d of the
//              centre, so that a coat of "radius" r covers the area pi r^2 whatever the
//              shape of the surface (the paper's coat area).
// On a flat reference all three agree (a disk's coat); on a sphere of radius R with the
// centre on it, s = R theta (geodesic) and 2 R sin(theta/2) (area).
//
// A(d) is measured exactly on the display mesh with the geodesic distance interpolated
// linearly over each triangle (coat_coordinate.cpp), so it converges like the distance.

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "memshell/mesh/triangle_mesh.h"
#include "memshell/scene/case.h"

namespace memshell::mesh::io {
class GeodesicDistance;
}

namespace memshell::scene {

class CoatCoordinate {
 public:
  /// @param[in] field            the coat (its centre and coordinate kind)
  /// @param[in] reference_mesh   refined display mesh of the reference limit surface (nm);
  ///                             unused for coordinate = radius
  /// @param[in] qp_points        reference quadrature points (nm), flat over elements
  CoatCoordinate(const H0Field& field, const mesh::TriangleMesh& reference_mesh,
                 const std::vector<Eigen::Vector3d>& qp_points);
  ~CoatCoordinate();
  CoatCoordinate(CoatCoordinate&&) noexcept;
  CoatCoordinate& operator=(CoatCoordinate&&) noexcept;

  /// s at the quadrature points (nm), in the order given.
  const std::vector<double>& at_quadrature_points() const { return qp_s_; }
  /// s at other reference points (nm), e.g. display vertices.
  std::vector<double> at(const std::vector<Eigen::Vector3d>& points) const;
  /// Whether this coordinate was built for the coat's centre and kind (a continuation may
  /// ramp the coat's radius or values, but not move it).
  bool matches(const H0Field& field) const;

 private:
  double area_coordinate(double d) const;
  H0Field::Coordinate kind_;
  Eigen::Vector3d center_;
  std::unique_ptr<mesh::io::GeodesicDistance> geodesic_;
  std::vector<double> qp_s_;
  double grid_step_ = 1.0;               // area coordinate: A(t) on t = k grid_step_
  std::vector<double> cumulative_area_;
};

/// H0(s) = out + (in - out) 1/2 (1 - tanh((s - radius)/width)); a sharp edge for width 0.
double coat_profile(const H0Field& field, double s);

}  // namespace memshell::scene
