// The clamped-annulus problem of the Piezo footprint case at small slope against the linear
// (Monge) solution: inner rim r = a held at z = 0 with tangent angle -phi (the membrane
// falls away from the dome), outer rim r = R free in z with zero vertical force and zero
// moment (the roller). Monge (small slopes, kB = 2 kappa): h = c1 + c3 K0(r/l) + c4 I0(r/l),
// l = sqrt(kB/(2 gamma)); zero vertical force removes the ln r term, h'(a) = -tan(phi),
// lap h(R) = 0; u(a) = h(a) - h(R) = c3 K0(a/l) + c4 I0(a/l).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "memshell/axisymmetric/measures.h"
#include "memshell/axisymmetric/solve.h"

namespace memshell::axisymmetric {
namespace {

double monge_u_a(double a, double R, double kB, double gamma, double tan_phi) {
  const double l = std::sqrt(kB / (2.0 * gamma));
  // -c3 K1(a/l)/l + c4 I1(a/l)/l = -tan phi and c3 K0(R/l) + c4 I0(R/l) = 0, written with
  // c4 = -c3 K0(R/l)/I0(R/l) (the ratio stays finite for R/l up to several hundred).
  const double ratio = std::cyl_bessel_k(0, R / l) / std::cyl_bessel_i(0, R / l);
  const double c3 =
      -tan_phi * l / (-std::cyl_bessel_k(1, a / l) - ratio * std::cyl_bessel_i(1, a / l));
  const double c4 = -c3 * ratio;
  return c3 * std::cyl_bessel_k(0, a / l) + c4 * std::cyl_bessel_i(0, a / l);
}

Problem annulus(double gamma, double phi, double R) {
  Problem p;
  p.kB = 30.0;
  p.tension = gamma;
  p.inner.r = 11.0;
  p.inner.z = 0.0;
  p.inner.psi = -phi;
  p.outer.r = R;  // z free (no vertical force), psi free (zero moment)
  return p;
}

TEST(Monge, SmallSlopeAnnulusMatchesTheLinearSolution) {
  // The nonlinear u(a) differs from the linear one by O(phi^2) relative: phi = 1e-4 puts
  // that at 1e-8, below the 1e-6 asked for.
  const double phi = 1e-4;
  for (double gamma : {1.0, 0.1, 0.01}) {
    const double R = 200.0;
    const double exact = monge_u_a(11.0, R, 30.0, gamma, std::tan(phi));
    for (double tol : {1e-4, 1e-5, 1e-6}) {
      // The residual tolerance is absolute for small quantities (mesh_refinement.h), and every
      // shape variable here is of size phi: the tolerance is given relative to phi.
      SolveOptions opt;
      opt.tolerance = tol * phi;
      const Solution s = solve_axisymmetric(annulus(gamma, phi, R), opt);
      ASSERT_TRUE(s.converged) << s.reason;
      const double u = s.z[0] - s.z[s.nodes - 1];
      std::printf(
          "Monge gamma %.2f tol %.0e: u(a) = %.9e nm, linear %.9e, rel. diff %+.2e, nodes %d\n",
          gamma, tol, u, exact, u / exact - 1.0, s.nodes);
      EXPECT_NEAR(u / exact, 1.0, 1e-6) << gamma << " " << tol;
      EXPECT_NEAR(s.axial_force, 0.0, 1e-12);
    }
  }
}

TEST(Monge, SmallSlopeFootprintMatchesTheLinearSolution) {
  // The radius where u falls to 0.1 u(a): on the Monge profile u(r) = c3 K0(r/l) + c4 I0(r/l)
  // by bisection, on the 1D solution by footprint_radius.
  const double phi = 1e-4, R = 200.0, a = 11.0, kB = 30.0;
  for (double gamma : {1.0, 0.1, 0.01}) {
    const double l = std::sqrt(kB / (2.0 * gamma));
    const double ratio = std::cyl_bessel_k(0, R / l) / std::cyl_bessel_i(0, R / l);
    auto u = [&](double r) {
      return std::cyl_bessel_k(0, r / l) - ratio * std::cyl_bessel_i(0, r / l);
    };
    double lo = a, hi = R;
    for (int k = 0; k < 100; ++k) ((u(0.5 * (lo + hi)) > 0.1 * u(a)) ? lo : hi) = 0.5 * (lo + hi);
    SolveOptions opt;
    opt.tolerance = 1e-6 * phi;
    const Solution s = solve_axisymmetric(annulus(gamma, phi, R), opt);
    ASSERT_TRUE(s.converged) << s.reason;
    std::printf("Monge footprint gamma %.2f: %.8f nm, linear %.8f nm\n", gamma,
                footprint_radius(s, 0.1), lo);
    EXPECT_NEAR(footprint_radius(s, 0.1) / lo, 1.0, 1e-6) << gamma;
  }
}

TEST(Monge, DeviationFromLinearGrowsAsPhiSquared) {
  // A test that the comparison above can fail: at larger angles the nonlinear answer must
  // leave the linear one, with a relative deviation ~ phi^2.
  const double gamma = 0.1, R = 200.0;
  double prev = 0.0;
  for (double phi : {0.02, 0.04, 0.08}) {
    const Solution s = solve_axisymmetric(annulus(gamma, phi, R));
    ASSERT_TRUE(s.converged) << s.reason;
    const double dev =
        (s.z[0] - s.z[s.nodes - 1]) / monge_u_a(11.0, R, 30.0, gamma, std::tan(phi)) - 1.0;
    if (prev != 0.0) {
      EXPECT_NEAR(dev / prev, 4.0, 0.1) << phi;
    }
    prev = dev;
  }
  EXPECT_GT(std::abs(prev), 1e-4);
}

}  // namespace
}  // namespace memshell::axisymmetric
