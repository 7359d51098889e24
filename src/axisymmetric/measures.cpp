#include "memshell/axisymmetric/measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace memshell::axisymmetric {

double mean_radius(const Solution& s, double z_lo, double z_hi) {
  // Each segment of the meridian (linear between mesh points) clipped to the band.
  double num = 0.0, den = 0.0;
  for (int i = 0; i + 1 < s.nodes; ++i) {
    const double za = s.z[i], zb = s.z[i + 1];
    double wa = 0.0, wb = 1.0;  // the clipped part, as fractions of the segment
    if (za == zb) {
      if (za < z_lo || za > z_hi) continue;
    } else {
      const double w_lo = (z_lo - za) / (zb - za), w_hi = (z_hi - za) / (zb - za);
      wa = std::max(0.0, std::min(w_lo, w_hi));
      wb = std::min(1.0, std::max(w_lo, w_hi));
      if (wb <= wa) continue;
    }
    const double ds = (s.s[i + 1] - s.s[i]) * (wb - wa);
    const double ra = s.r[i] + wa * (s.r[i + 1] - s.r[i]), rb = s.r[i] + wb * (s.r[i + 1] - s.r[i]);
    num += ds * (ra * ra + ra * rb + rb * rb) / 3.0;  // r dA / 2 pi = r^2 ds, r linear in s
    den += 0.5 * ds * (ra + rb);                      // dA / 2 pi = r ds
  }
  return den > 0.0 ? num / den : std::nan("");
}

double neck_radius(const Solution& s) {
  int k = 1;
  while (k + 1 < s.nodes && s.r[k + 1] >= s.r[k]) ++k;
  double neck = INFINITY;
  if (k + 1 >= s.nodes) return neck;
  for (int j = k; j < s.nodes; ++j) neck = std::min(neck, s.r[j]);
  return neck;
}

namespace {

/// Cubic Hermite in s of a meridian coordinate on segment i, with slopes d/ds from psi
/// (r' = cos psi, z' = sin psi): 4th-order accurate between the mesh points, as the
/// collocation solution itself.
double hermite(const Solution& s, const Eigen::VectorXd& v, bool is_z, int i, double th) {
  const double h = s.s[i + 1] - s.s[i];
  const double d0 = is_z ? std::sin(s.psi[i]) : std::cos(s.psi[i]);
  const double d1 = is_z ? std::sin(s.psi[i + 1]) : std::cos(s.psi[i + 1]);
  const double t2 = th * th, t3 = t2 * th;
  return (2 * t3 - 3 * t2 + 1) * v[i] + (t3 - 2 * t2 + th) * h * d0 +
         (-2 * t3 + 3 * t2) * v[i + 1] + (t3 - t2) * h * d1;
}

}  // namespace

double footprint_radius(const Solution& s, double fraction) {
  const double zL = s.z[s.nodes - 1];
  const double target = zL + fraction * (s.z[0] - zL);
  for (int i = 0; i + 1 < s.nodes; ++i) {
    const double a = s.z[i] - target, b = s.z[i + 1] - target;
    if (a == 0.0) return s.r[i];
    if ((a > 0.0) == (b > 0.0)) continue;
    // Bisection on the Hermite cubic of z over the bracketing segment.
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double zm = hermite(s, s.z, true, i, mid) - target;
      if ((zm > 0.0) == (a > 0.0))
        lo = mid;
      else
        hi = mid;
    }
    return hermite(s, s.r, false, i, 0.5 * (lo + hi));
  }
  return std::nan("");
}

ForceMaximum locate_force_maximum(const Problem& problem, const Curve& curve,
                                  const SolveOptions& options, double height_tol) {
  ForceMaximum out;
  const auto& pts = curve.points;
  if (pts.size() < 3) return out;
  size_t im = 0;
  for (size_t i = 0; i < pts.size(); ++i)
    if (pts[i].axial_force > pts[im].axial_force) im = i;
  if (im == 0 || im + 1 == pts.size()) return out;  // the maximum is not bracketed
  std::array<double, 3> x{pts[im - 1].inner_height, pts[im].inner_height, pts[im + 1].inner_height};
  std::array<double, 3> y{pts[im - 1].axial_force, pts[im].axial_force, pts[im + 1].axial_force};
  // Warm starts: the curve's solution at the best sampled point (or its last one, if the
  // curve kept no solutions), then the latest solve.
  const Solution& near = curve.solutions.size() == pts.size() ? curve.solutions[im] : curve.last;
  Solution start = solve_axisymmetric(with_load(problem, Load::inner_height, x[1]), near, options);
  ++out.solves;
  if (!start.converged) return out;
  for (int it = 0; it < 30; ++it) {
    const double d = (x[0] - x[1]) * (x[0] - x[2]) * (x[1] - x[2]);
    const double a = (x[2] * (y[1] - y[0]) + x[1] * (y[0] - y[2]) + x[0] * (y[2] - y[1])) / d;
    const double b =
        (x[2] * x[2] * (y[0] - y[1]) + x[1] * x[1] * (y[2] - y[0]) + x[0] * x[0] * (y[1] - y[2])) /
        d;
    if (!(a < 0.0)) return out;  // not a maximum
    const double xv = -b / (2.0 * a);
    const Solution s =
        solve_axisymmetric(with_load(problem, Load::inner_height, xv), start, options);
    ++out.solves;
    if (!s.converged) return out;
    start = s;
    double moved = std::abs(xv - x[0]);
    for (double xk : x) moved = std::min(moved, std::abs(xv - xk));
    // Keep the best three: drop the lowest point.
    const int worst = static_cast<int>(std::min_element(y.begin(), y.end()) - y.begin());
    x[worst] = xv;
    y[worst] = s.axial_force;
    out.height = xv;
    out.force = s.axial_force;
    if (moved < height_tol) {
      out.converged = true;
      return out;
    }
  }
  return out;
}

}  // namespace memshell::axisymmetric
