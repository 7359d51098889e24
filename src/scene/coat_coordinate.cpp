#include "memshell/scene/coat_coordinate.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>

#include <Eigen/Geometry>

#include "memshell/mesh/io/geodesic_distance.h"

namespace memshell::scene {

CoatCoordinate::CoatCoordinate(const H0Field& field, const mesh::TriangleMesh& reference_mesh,
                               const std::vector<Eigen::Vector3d>& qp_points)
    : kind_(field.coordinate), center_(field.center) {
  if (kind_ == H0Field::Coordinate::radius) {
    qp_s_ = at(qp_points);
    return;
  }
  geodesic_ = std::make_unique<mesh::io::GeodesicDistance>(reference_mesh, center_);
  const std::vector<double> d = (*geodesic_)(qp_points);
  if (kind_ == H0Field::Coordinate::geodesic) {
    qp_s_ = d;
    return;
  }
  // Area coordinate: A(t) = area of {geodesic distance < t} of the display mesh, with the
  // distance linear on each triangle. For a triangle of area T and sorted vertex distances
  // a <= b <= c the part below t is exactly
  //   T (t - a)^2 / ((b - a)(c - a))          for a <= t <= b,
  //   T [1 - (c - t)^2 / ((c - a)(c - b))]    for b <= t <= c,
  // (the level line cuts off a triangle similar to the corner's). Summed on a uniform grid
  // of t; A is C1 in t, so linear interpolation on the grid is O(dt^2).
  const std::vector<double> dv = (*geodesic_)(reference_mesh.positions.raw());
  double d_max = 0.0;
  for (const double x : dv)
    if (std::isfinite(x)) d_max = std::max(d_max, x);
  constexpr int kGrid = 8192;
  grid_step_ = d_max > 0.0 ? d_max / kGrid : 1.0;
  cumulative_area_.assign(kGrid + 1, 0.0);
  std::vector<double> above(kGrid + 2, 0.0);  // difference array of whole triangles
  for (const mesh::Face& f : reference_mesh.faces) {
    const Eigen::Vector3d p0 = reference_mesh.positions[f[0]], p1 = reference_mesh.positions[f[1]],
                          p2 = reference_mesh.positions[f[2]];
    const double T = 0.5 * (p1 - p0).cross(p2 - p0).norm();
    double d[3] = {dv[f[0].index()], dv[f[1].index()], dv[f[2].index()]};
    if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2])) continue;
    std::sort(d, d + 3);
    const double a = d[0], b = d[1], c = d[2];
    const int k0 = static_cast<int>(std::ceil(a / grid_step_));
    const int k1 = std::min(kGrid, static_cast<int>(std::floor(c / grid_step_)));
    for (int k = k0; k <= k1; ++k) {
      const double t = k * grid_step_;
      double part = T;
      if (t < b) {
        part = (b - a) * (c - a) > 0.0 ? T * (t - a) * (t - a) / ((b - a) * (c - a)) : 0.0;
      } else if (t < c) {
        part = T * (1.0 - (c - t) * (c - t) / ((c - a) * (c - b)));
      }
      cumulative_area_[k] += part;
    }
    above[std::max(0, k1 + 1)] += T;
  }
  double whole = 0.0;
  for (int k = 0; k <= kGrid; ++k) {
    whole += above[k];
    cumulative_area_[k] += whole;
  }
  qp_s_.resize(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) qp_s_[i] = area_coordinate(d[i]);
}

CoatCoordinate::~CoatCoordinate() = default;
CoatCoordinate::CoatCoordinate(CoatCoordinate&&) noexcept = default;
CoatCoordinate& CoatCoordinate::operator=(CoatCoordinate&&) noexcept = default;

bool CoatCoordinate::matches(const H0Field& field) const {
  return field.coordinate == kind_ && field.center == center_;
}

double CoatCoordinate::area_coordinate(double d) const {
  if (cumulative_area_.empty() || !std::isfinite(d)) return std::numeric_limits<double>::infinity();
  const double x = std::max(0.0, d) / grid_step_;
  const std::size_t k = static_cast<std::size_t>(x);
  if (k + 1 >= cumulative_area_.size()) return std::sqrt(cumulative_area_.back() / std::numbers::pi);
  const double t = x - static_cast<double>(k);
  const double a = (1.0 - t) * cumulative_area_[k] + t * cumulative_area_[k + 1];
  return std::sqrt(a / std::numbers::pi);
}

std::vector<double> CoatCoordinate::at(const std::vector<Eigen::Vector3d>& points) const {
  std::vector<double> s(points.size());
  if (kind_ == H0Field::Coordinate::radius) {
    for (std::size_t i = 0; i < points.size(); ++i) s[i] = (points[i] - center_).norm();
    return s;
  }
  s = (*geodesic_)(points);
  if (kind_ == H0Field::Coordinate::area)
    for (double& v : s) v = area_coordinate(v);
  return s;
}

double coat_profile(const H0Field& f, double s) {
  const double step = f.width > 0.0 ? 0.5 * (1.0 - std::tanh((s - f.radius) / f.width))
                                    : (s <= f.radius ? 1.0 : 0.0);
  return f.value_outside + (f.value_inside - f.value_outside) * step;
}

}  // namespace memshell::scene
