#include "memshell/measures/neck_shape.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <Eigen/Eigenvalues>

#include "memshell/discretisation/surface_point.h"

namespace memshell::measures {

NeckShape neck_shape(const discretisation::LoopSurface& surface,
                     const Eigen::Vector3d& axis_point, const Eigen::Vector3d& axis,
                     double height, double half_width) {
  const Eigen::Vector3d d = axis.normalized();
  // An orthonormal frame (e_u, e_v) of the plane perpendicular to the axis.
  Eigen::Vector3d eu = d.unitOrthogonal();
  const Eigen::Vector3d ev = d.cross(eu);
  double V = 0, Su = 0, Sv = 0, Iuu = 0, Ivv = 0, Iuv = 0, area = 0, flux = 0;
  // The band's points (u, v, n_u, n_v, dA), kept for the second pass about the centroid.
  std::vector<std::array<double, 5>> band;
  Eigen::MatrixX3d pts;
  for (const auto& e : surface.elements()) {
    pts = surface.element_points(e);
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto sp = discretisation::surface_point(discretisation::make_jet<double>(pts, e.at(q)));
      const Eigen::Vector3d r = sp.x - axis_point;
      if (std::abs(r.dot(d) - height) > half_width) continue;
      const double dA = sp.area_element * e.weights[q];
      const double u = r.dot(eu), v = r.dot(ev);
      const double nu = sp.normal.dot(eu), nv = sp.normal.dot(ev);
      area += dA;
      band.push_back({u, v, nu, nv, dA});
      const double rho = std::hypot(u, v);
      if (rho > 0.0) flux += (u * nu + v * nv) / rho * dA;
      V += 0.5 * (u * nu + v * nv) * dA;
      Su += 0.5 * u * u * nu * dA;
      Sv += 0.5 * v * v * nv * dA;
      Iuu += u * u * u * nu * dA / 3.0;
      Ivv += v * v * v * nv * dA / 3.0;
      Iuv += 0.5 * u * u * v * nu * dA;
    }
  }
  NeckShape out;
  out.band_area = area;
  if (V == 0.0) return out;
  const Eigen::Vector2d c(Su / V, Sv / V);
  out.offset = c.norm();
  // The same radius about the centroid: ρ̂ from c instead of the axis (V is unchanged: the
  // divergence of ½(u − c_u, v − c_v) is 1 as well, and the caps carry no flux).
  double flux_c = 0.0;
  for (const auto& [u, v, nu, nv, dA] : band) {
    const double du = u - c[0], dv = v - c[1], rho = std::hypot(du, dv);
    if (rho > 0.0) flux_c += (du * nu + dv * nv) / rho * dA;
  }
  out.centred_radius = flux_c != 0.0 ? 2.0 * V / flux_c : 0.0;
  Eigen::Matrix2d J;
  J << Iuu / V, Iuv / V, Iuv / V, Ivv / V;
  J -= c * c.transpose();
  const Eigen::Vector2d lam = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(J).eigenvalues();
  // 2V / ∫ n·ρ̂ dA: both scale with the band's effective height (points are kept by
  // height), which cancels; R for a round section.
  out.radius = flux != 0.0 ? 2.0 * V / flux : 0.0;
  // An ellipse a, b has J = diag(a², b²)/4.
  out.major = 2.0 * std::sqrt(std::max(0.0, lam[1]));
  out.minor = 2.0 * std::sqrt(std::max(0.0, lam[0]));
  out.axis_ratio = out.minor > 0.0 ? out.major / out.minor : 0.0;
  return out;
}

}  // namespace memshell::measures
