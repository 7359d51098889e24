// Measures on meridians with known answers: the band-averaged radius of a cylinder and of
// a cone (clipped at the band edges), the footprint of an exponential profile.

#include "memshell/axisymmetric/measures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace memshell::axisymmetric {
namespace {

/// A meridian from points (r_i, z_i), arc length and psi from the chords (exact for
/// straight meridians).
Solution meridian(const Eigen::VectorXd& r, const Eigen::VectorXd& z) {
  Solution s;
  s.nodes = static_cast<int>(r.size());
  s.r = r;
  s.z = z;
  s.s.setZero(s.nodes);
  s.psi.setZero(s.nodes);
  for (int i = 1; i < s.nodes; ++i)
    s.s[i] = s.s[i - 1] + std::hypot(r[i] - r[i - 1], z[i] - z[i - 1]);
  for (int i = 0; i < s.nodes; ++i) {
    const int j = i + 1 < s.nodes ? i : i - 1;
    s.psi[i] = std::atan2(z[j + 1] - z[j], r[j + 1] - r[j]);
  }
  s.arc_length = s.s[s.nodes - 1];
  return s;
}

TEST(Measures, MeanRadiusOfACylinderAndACone) {
  const int n = 7;
  const Eigen::VectorXd z = Eigen::VectorXd::LinSpaced(n, 10.0, 0.0);  // running down the tube
  const Solution cyl = meridian(Eigen::VectorXd::Constant(n, 3.0), z);
  EXPECT_NEAR(mean_radius(cyl, 2.3, 7.1), 3.0, 1e-14);
  // Cone r = z: int r^2 dz / int r dz over [2.3, 7.1], exact for a straight meridian on any
  // mesh, also with the band's edges in the middle of segments (mesh points 0, 2, ..., 10).
  const Eigen::VectorXd zc = Eigen::VectorXd::LinSpaced(6, 0.0, 10.0);
  const Solution cone = meridian(zc, zc);
  const double a = 2.3, b = 7.1;
  const double exact = (b * b * b - a * a * a) / 3.0 / ((b * b - a * a) / 2.0);
  EXPECT_NEAR(mean_radius(cone, a, b), exact, 1e-13);
  EXPECT_TRUE(std::isnan(mean_radius(cyl, 20.0, 30.0)));
}

TEST(Measures, FootprintOfAnExponentialProfile) {
  // z = e^{-(r - a)/l} (r from a to a + 20 l), psi from the exact slope: the footprint at
  // fraction 0.1 is a + l ln 10 up to the e^{-20} tail and the Hermite error.
  const double a = 11.0, l = 4.0;
  const int n = 201;
  Solution s;
  s.nodes = n;
  s.r = Eigen::VectorXd::LinSpaced(n, a, a + 20 * l);
  s.z.resize(n);
  s.psi.resize(n);
  s.s.resize(n);
  for (int i = 0; i < n; ++i) {
    s.z[i] = std::exp(-(s.r[i] - a) / l);
    s.psi[i] = std::atan(-s.z[i] / l);
  }
  // Arc length by a fine quadrature of sqrt(1 + z'^2) dr.
  s.s[0] = 0.0;
  for (int i = 1; i < n; ++i) {
    double acc = 0.0;
    const int m = 200;
    for (int k = 0; k < m; ++k) {
      const double r = s.r[i - 1] + (k + 0.5) * (s.r[i] - s.r[i - 1]) / m;
      const double dz = std::exp(-(r - a) / l) / l;
      acc += std::sqrt(1 + dz * dz) * (s.r[i] - s.r[i - 1]) / m;
    }
    s.s[i] = s.s[i - 1] + acc;
  }
  const double zL = s.z[n - 1];
  const double exact = a - l * std::log(0.1 + 0.9 * zL);  // e^{-(r-a)/l} - zL = 0.1 (1 - zL)
  EXPECT_NEAR(footprint_radius(s, 0.1), exact, 1e-5);
  EXPECT_TRUE(std::isnan(footprint_radius(s, -0.5)));
}

}  // namespace
}  // namespace memshell::axisymmetric
