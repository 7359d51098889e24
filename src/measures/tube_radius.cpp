#include "memshell/measures/tube_radius.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "memshell/discretisation/surface_point.h"

namespace memshell::measures {

TubeRadius tube_radius(const discretisation::LoopSurface& surface,
                       const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
                       double above_base, double below_tip, double max_distance) {
  const Eigen::Vector3d n = axis.normalized();
  struct Sample {
    double h, r, dA;
  };
  std::vector<Sample> samples;
  TubeRadius out;
  out.tip_height = -std::numeric_limits<double>::infinity();
  Eigen::MatrixX3d pts;
  for (const auto& e : surface.elements()) {
    pts = surface.element_points(e);
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto sp = discretisation::surface_point(discretisation::make_jet<double>(pts, e.at(q)));
      const Eigen::Vector3d d = sp.x - axis_point;
      const double h = d.dot(n);
      samples.push_back({h, (d - h * n).norm(), sp.area_element * e.weights[q]});
      out.tip_height = std::max(out.tip_height, h);
    }
  }
  // The limit points of the control vertices reach higher than the quadrature points at a
  // pointed tip.
  const Eigen::MatrixX3d limit = surface.limit_positions();
  for (Eigen::Index i = 0; i < limit.rows(); ++i)
    out.tip_height = std::max(out.tip_height, (limit.row(i).transpose() - axis_point).dot(n));
  out.band_low = above_base;
  out.band_high = out.tip_height - below_tip;
  if (out.band_high <= out.band_low) return out;  // no tube yet: radius 0
  double area = 0.0, sum = 0.0, sum2 = 0.0;
  for (const auto& s : samples) {
    if (s.h < out.band_low || s.h > out.band_high || s.r > max_distance) continue;
    area += s.dA;
    sum += s.r * s.dA;
    sum2 += s.r * s.r * s.dA;
  }
  if (area <= 0.0) return out;
  out.band_area = area;
  out.radius = sum / area;
  out.spread = std::sqrt(std::max(0.0, sum2 / area - out.radius * out.radius));
  return out;
}

}  // namespace memshell::measures
