// A tether pulled out of a tense membrane disk (the 3D case's geometry: a rigid patch of
// radius 5 nm at the tip, a clamped rim at 30 nm, kB = 20 pN nm (kB = 2 kappa), gamma = 0.1
// pN/nm): Derenyi's force and radius for a long tether, and the force maximum followed both
// under displacement control and, through a limit point, under force control.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/solve.h"

namespace memshell::axisymmetric {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kB = 20.0, gamma_ = 0.1;
const double f0 = 2.0 * kPi * std::sqrt(kB * gamma_);  // Derenyi et al. 2002
const double R0 = 0.5 * std::sqrt(kB / gamma_);

Problem tether(bool force_control) {
  Problem p;
  p.kB = kB;
  p.tension = gamma_;
  p.inner.r = 5.0;  // the rigid patch, 0.71 R0
  p.inner.psi = 0.0;
  if (!force_control) p.inner.z = 0.0;
  p.outer.r = 30.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  return p;
}

/// Vertex (x, y) of the parabola through three points.
std::pair<double, double> vertex(double x0, double y0, double x1, double y1, double x2, double y2) {
  const double d = (x0 - x1) * (x0 - x2) * (x1 - x2);
  const double a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
  const double b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
  const double c = y0 - a * x0 * x0 - b * x0;
  return {-b / (2 * a), c - b * b / (4 * a)};
}

TEST(Tether, LongTetherHasDerenyiForceAndRadius) {
  // 50 R0 long: the end effects on the force and on the radius at half height decay
  // exponentially along the tube (measured: f/f0 - 1 = 8e-8 at 30 R0, 0.00006 in R/R0).
  ContinuationOptions opt;
  opt.start = 0.0;
  opt.stop = 50.0 * R0;
  opt.solve.tolerance = 1e-4;
  const Curve c = trace_load(tether(false), Load::inner_height, opt);
  ASSERT_TRUE(c.reached_stop) << c.reason;
  const Problem p = with_load(tether(false), Load::inner_height, opt.stop);
  double prev_f = 0.0;
  for (double tol : {1e-4, 1e-5, 1e-6}) {
    SolveOptions so;
    so.tolerance = tol;
    const Solution s = solve_axisymmetric(p, c.last, so);
    ASSERT_TRUE(s.converged) << s.reason;
    const double f = s.axial_force / f0 - 1.0;
    const double R = radius_at_height(s, 0.5 * opt.stop) / R0 - 1.0;
    std::printf("tether 50 R0, tol %.0e: f/f0 - 1 = %+.3e, R(L/2)/R0 - 1 = %+.3e, nodes %d\n", tol,
                f, R, s.nodes);
    EXPECT_LT(std::abs(f), 2e-6) << tol;
    EXPECT_LT(std::abs(R), 1e-6) << tol;
    if (tol == 1e-6) {
      EXPECT_LT(std::abs(f), 1e-6);
    }
    if (prev_f != 0.0) {
      EXPECT_LT(std::abs(f), std::abs(prev_f) + 1e-9);
    }
    prev_f = f;
  }
}

TEST(Tether, ForceControlPassesTheLimitPointAtTheDisplacementControlMaximum) {
  // Displacement control: f(L) rises to a maximum (the overshoot), then falls to f0.
  ContinuationOptions d;
  d.start = 0.0;
  d.stop = 5.0 * R0;
  d.step = 0.05;
  d.max_step = 0.05;
  d.solve.tolerance = 1e-6;
  const Curve dc = trace_load(tether(false), Load::inner_height, d);
  ASSERT_TRUE(dc.reached_stop) << dc.reason;
  size_t im = 0;
  for (size_t i = 0; i < dc.points.size(); ++i)
    if (dc.points[i].axial_force > dc.points[im].axial_force) im = i;
  ASSERT_GT(im, 0u);
  ASSERT_LT(im + 1, dc.points.size());
  const auto [Ld, fd] = vertex(dc.points[im - 1].inner_height, dc.points[im - 1].axial_force,
                               dc.points[im].inner_height, dc.points[im].axial_force,
                               dc.points[im + 1].inner_height, dc.points[im + 1].axial_force);
  EXPECT_GT(fd / f0, 1.2);  // a real overshoot

  // Force control: the same equilibria, the maximum is a limit point of the force.
  ContinuationOptions f;
  f.start = 0.0;
  f.stop = 1.1 * f0;
  f.limit_points = 1;
  f.step = 0.05;
  f.max_step = 0.05;
  f.solve.tolerance = 1e-6;
  const Curve fc = trace_load(tether(true), Load::inner_force, f);
  ASSERT_TRUE(fc.reached_stop) << fc.reason;
  ASSERT_EQ(fc.limit_points.size(), 1u);
  const int k = fc.limit_points[0];
  const auto [Lf, ff] =
      vertex(fc.points[k - 1].inner_height, fc.points[k - 1].load, fc.points[k].inner_height,
             fc.points[k].load, fc.points[k + 1].inner_height, fc.points[k + 1].load);
  std::printf(
      "force maximum: displacement control %.6f f0 at %.4f R0, force control %.6f f0 at %.4f R0\n",
      fd / f0, Ld / R0, ff / f0, Lf / R0);
  EXPECT_NEAR(ff / fd, 1.0, 1e-4);
  EXPECT_NEAR(Lf / Ld, 1.0, 2e-2);
  // On both paths the force is the reaction -2 pi lz, so under force control it must equal
  // the applied load at every point.
  for (const CurvePoint& q : fc.points) EXPECT_NEAR(q.axial_force, q.load, 1e-9 * f0);
  // Beyond the maximum the tether lengthens while the force falls.
  EXPECT_GT(fc.points.back().inner_height, fc.points[k].inner_height);
  EXPECT_LT(fc.points.back().load, ff);
}

void expect_force_is_energy_derivative(const Problem& base, double height) {
  ContinuationOptions opt;
  opt.stop = height;
  opt.solve.tolerance = 1e-7;
  const Curve c = trace_load(base, Load::inner_height, opt);
  ASSERT_TRUE(c.reached_stop) << c.reason;
  const double h = 1e-3;
  SolveOptions so;
  so.tolerance = 1e-8;
  const Solution sp =
      solve_axisymmetric(with_load(base, Load::inner_height, height + h), c.last, so);
  const Solution sm =
      solve_axisymmetric(with_load(base, Load::inner_height, height - h), c.last, so);
  const Solution s0 = solve_axisymmetric(with_load(base, Load::inner_height, height), c.last, so);
  ASSERT_TRUE(sp.converged && sm.converged && s0.converged);
  const double dE = (sp.total_energy - sm.total_energy) / (2 * h);
  EXPECT_NEAR(dE / s0.axial_force, 1.0, 1e-6);
}

TEST(Tether, ForceIsTheDerivativeOfTheEnergy) {
  // f = dE/dL of the tip height at fixed rim (E = bending + Gaussian + tension energy - pV):
  // the multiplier lz is the conjugate force, checked against a central difference of solves.
  expect_force_is_energy_derivative(tether(false), 3.0 * R0);
}

TEST(Tether, ForceIsTheDerivativeOfTheEnergyWithCoatPressureAndKG) {
  // The same identity with a coat of spontaneous curvature on the first 600 nm^2 (tied to the
  // area coordinate, so its multiplier eta enters), a pressure and a Gaussian modulus: it
  // holds only if the eta and pressure terms of the shape equations are right.
  Problem p = tether(false);
  p.kG = -0.8 * kB;
  p.pressure = 2e-3;
  p.H0 = {0.0, -0.05, 600.0, 40.0};
  expect_force_is_energy_derivative(p, 2.0 * R0);
}

}  // namespace
}  // namespace memshell::axisymmetric
