#include "scene/monge_annulus.h"

#include <cmath>

#include <Eigen/Dense>

#include "memshell/core/error.h"

namespace memshell::scene {

double MongeAnnulus::height(double r) const {
  const double x = r / lambda;
  return c[0] + c[1] * std::log(r) + c[2] * std::cyl_bessel_k(0.0, x) +
         c[3] * std::cyl_bessel_i(0.0, x);
}

double MongeAnnulus::slope(double r) const {
  // K0' = -K1, I0' = I1.
  const double x = r / lambda;
  return c[1] / r - c[2] * std::cyl_bessel_k(1.0, x) / lambda +
         c[3] * std::cyl_bessel_i(1.0, x) / lambda;
}

MongeAnnulus solve_monge_annulus(double a, double R, double kB, double gamma, double slope,
                                 MongeAnnulus::Outer outer, double h_outer) {
  if (!(a > 0 && R > a && kB > 0 && gamma > 0))
    throw Error("solve_monge_annulus needs 0 < a < R, kB > 0, gamma > 0");
  MongeAnnulus m;
  m.a = a;
  m.R = R;
  m.lambda = std::sqrt(kB / (2 * gamma));
  const double l = m.lambda;
  auto K = [&](double nu, double r) { return std::cyl_bessel_k(nu, r / l); };
  auto I = [&](double nu, double r) { return std::cyl_bessel_i(nu, r / l); };
  // Rows: value and derivative of (1, ln r, K0, I0). The I0 column is scaled by
  // 1/I0(R/lambda) so that the system stays well conditioned for R >> lambda.
  const double si = 1.0 / I(0, R);
  Eigen::Matrix4d A;
  Eigen::Vector4d b;
  A.row(0) << 1, std::log(a), K(0, a), I(0, a) * si;
  b[0] = 0.0;
  A.row(1) << 0, 1 / a, -K(1, a) / l, I(1, a) / l * si;
  b[1] = slope;
  if (outer == MongeAnnulus::Outer::clamped) {
    A.row(2) << 1, std::log(R), K(0, R), I(0, R) * si;
    b[2] = h_outer;
    A.row(3) << 0, 1 / R, -K(1, R) / l, I(1, R) / l * si;
    b[3] = 0.0;
  } else {
    // lap K0(r/l) = K0/l^2, lap I0(r/l) = I0/l^2, lap of 1 and ln r vanish.
    A.row(2) << 0, 0, K(0, R) / (l * l), I(0, R) / (l * l) * si;
    b[2] = 0.0;
    A.row(3) << 0, 1, 0, 0;
    b[3] = 0.0;
  }
  const Eigen::Vector4d c = A.fullPivLu().solve(b);
  m.c = {c[0], c[1], c[2], c[3] * si};
  return m;
}

double monge_footprint_radius(const MongeAnnulus& m, double fraction) {
  const double ref = m.height(m.R), u_rim = m.height(m.a) - ref;
  auto f = [&](double r) { return (m.height(r) - ref) / u_rim - fraction; };
  double lo = m.a, hi = m.R;
  if (f(hi) > 0) return m.R;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace memshell::scene
