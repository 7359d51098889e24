#pragma once
// Test reference, not product code: linear (small-slope) Monge solution of a tense membrane annulus a <= r <= R, the
// reference for the Piezo1 footprint case (docs/tutorials/piezo.md). The energy
//   E = int [ kB/4 (lap h)^2 + gamma/2 |grad h|^2 ] dA     (kB = 2 kappa; w = kB H^2 with
// H = lap h / 2 to first order) has the Euler-Lagrange equation lap (lap - 1/lambda^2) h = 0,
// lambda = sqrt(kB / (2 gamma)), whose axisymmetric solutions are
//   h(r) = c1 + c2 ln r + c3 K0(r/lambda) + c4 I0(r/lambda).
// Four boundary conditions fix c1..c4. Inner rim: h(a) = 0 and h'(a) = slope. Outer rim:
//  - clamped: h(R) = h_outer, h'(R) = 0;
//  - roller (free to move along z, slope free; the natural conditions): zero bending
//    moment, lap h(R) = 0 (kG = 0), and zero vertical shear, kappa (lap h)' - gamma h' = 0,
//    which for this family is exactly c2 = 0 (the K0, I0 terms carry no net force).
// With slope = -tan(phi) this is the linearised slope condition of the case's inner rim.

#include <array>

namespace memshell::scene {

struct MongeAnnulus {
  enum class Outer { clamped, roller };
  double a = 0.0;       ///< inner radius (nm)
  double R = 0.0;       ///< outer radius (nm)
  double lambda = 0.0;  ///< decay length sqrt(kB/(2 gamma)) (nm)
  std::array<double, 4> c{};  ///< c1 (nm), c2 (nm), c3 (nm), c4 (nm)

  double height(double r) const;  ///< h(r) (nm)
  double slope(double r) const;   ///< h'(r)
};

/// Solves for c1..c4.
/// @param[in] a, R      radii (nm), 0 < a < R
/// @param[in] kB        bending modulus kB = 2 kappa (pN nm), > 0
/// @param[in] gamma     tension (pN/nm), > 0
/// @param[in] slope     h'(a) at the inner rim (dimensionless)
/// @param[in] outer     outer-rim condition
/// @param[in] h_outer   clamped: height of the outer rim (nm)
MongeAnnulus solve_monge_annulus(double a, double R, double kB, double gamma, double slope,
                                 MongeAnnulus::Outer outer, double h_outer = 0.0);

/// Radius where h(r) - h(R) has fallen to fraction * (h(a) - h(R)) (bisection on the
/// monotone profile; nm).
double monge_footprint_radius(const MongeAnnulus& m, double fraction);

}  // namespace memshell::scene
