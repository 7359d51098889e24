// Coat-driven budding on the symmetric branch (the 3D cases budding_h0 and budding_area read
// as one meridian): a pole at the centre, a coat of spontaneous curvature by reference radius
// (Profile::radius), the disk's area held, the rim sliding in under the reservoir's tension.
//  - Jacobians of the new rows and of the radius profile against finite differences;
//  - the flat disk is the equilibrium at zero coat curvature, at the reservoir's tension;
//  - the energy is stationary: dE/dH0_coat = -2 int Q dH0/dH0_coat dA (Hellmann-Feynman) and
//    dE/dA = -tension, which fail if the area constraint, the frame tension or the coat
//    profile is wrong;
//  - h(0) at small H0 against the linear (Monge) bud;
//  - the bud height against H0 at three tolerances (the branch through the closing neck, by
//    arc length: budding_branch_test.cpp and bench_axisymmetric_budding);
//  - invalid frame tensions, areas and coat loads are named.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/shape_equations.h"
#include "memshell/axisymmetric/solve.h"
#include "memshell/core/error.h"

namespace memshell::axisymmetric {
namespace {

constexpr double kPi = std::numbers::pi;

// cases/budding_h0.toml: R = 400 nm, kB = 320 pN nm, gamma = 0.002 pN/nm, coat radius
// 80 nm with a 10 nm tanh edge. The 1D normal points to -z on a flat meridian running
// outwards, the 3D disk's to +z: the 3D H0 is -coat_H0 here, and the bud rises to z > 0.
Problem budding_problem(double coat_H0) {
  Problem p;
  p.kB = 320.0;
  p.tension = 0.002;
  p.H0.coat_H0 = -coat_H0;
  p.H0.coat_area = kPi * 80.0 * 80.0;
  p.H0.coat_width = 10.0;
  p.H0.profile = SpontaneousCurvature::Profile::radius;
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.0;
  p.outer.kind = End::Kind::rim;
  p.outer.guess_r = 400.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  p.outer.frame_tension = 0.002;
  p.area = kPi * 400.0 * 400.0;
  return p;
}

TEST(Budding, FlatDiskAtZeroCoatCurvatureCarriesTheReservoirTension) {
  const Solution s = solve_axisymmetric(budding_problem(0.0));
  ASSERT_TRUE(s.converged) << s.reason;
  EXPECT_NEAR(s.r[s.nodes - 1], 400.0, 1e-9);
  EXPECT_NEAR(s.z.cwiseAbs().maxCoeff(), 0.0, 1e-9);
  EXPECT_NEAR(s.tension, 0.002, 1e-12);
  EXPECT_NEAR(s.area, kPi * 400.0 * 400.0, 1e-6);
}

// The largest difference between the exact Jacobian and central differences of the right-
// hand side (at `where`) and of the boundary rows, at a state off any solution.
double jacobian_error(const ScaledProblem& sp, Where where) {
  const BvpSystem sys = make_shape_system(sp);
  Eigen::VectorXd y(kStateSize), yb(kStateSize), p(2);
  y << 0.3, where == Where::left_end ? 0.0 : 0.4, 0.1, -0.2, 0.05, 0.0, 0.3, 0.01, 0.2, 0.05;
  yb << 0.1, 0.95, 0.0, 0.3, 0.4, 0.0, 3.2, 0.02, 0.4, 0.1;
  p << 1.3, load_value(sp.p, sp.load);
  Eigen::VectorXd f, g, fp_, fm_, gp_, gm_;
  Eigen::MatrixXd fy, fpar, ga, gb, gpar, a1, a2, a3;
  sys.rhs(0.0, y, p, where, f, fy, fpar);
  sys.bc(y, yb, p, g, ga, gb, gpar);
  double worst = 0.0;
  const double h = 1e-6;
  for (int k = 0; k < 2 * kStateSize + 2; ++k) {
    Eigen::VectorXd yp = y, ym = y, bp = yb, bm = yb, pp = p, pm = p;
    Eigen::VectorXd col_f, col_g;
    if (k < kStateSize) {
      yp[k] += h, ym[k] -= h;
      col_f = fy.col(k), col_g = ga.col(k);
    } else if (k < 2 * kStateSize) {
      bp[k - kStateSize] += h, bm[k - kStateSize] -= h;
      col_f = Eigen::VectorXd::Zero(kStateSize), col_g = gb.col(k - kStateSize);
    } else {
      pp[k - 2 * kStateSize] += h, pm[k - 2 * kStateSize] -= h;
      col_f = fpar.col(k - 2 * kStateSize), col_g = gpar.col(k - 2 * kStateSize);
    }
    sys.rhs(0.0, yp, pp, where, fp_, a1, a2);
    sys.rhs(0.0, ym, pm, where, fm_, a1, a2);
    sys.bc(yp, bp, pp, gp_, a1, a2, a3);
    sys.bc(ym, bm, pm, gm_, a1, a2, a3);
    worst = std::max(worst, ((fp_ - fm_) / (2 * h) - col_f).lpNorm<Eigen::Infinity>());
    // The pole's radius row is fixed by the pole; the bc rows carry the frame tension and the
    // area constraint.
    worst = std::max(worst, ((gp_ - gm_) / (2 * h) - col_g).lpNorm<Eigen::Infinity>());
  }
  return worst;
}

TEST(Budding, JacobiansOfTheRadiusProfileFrameTensionAndAreaRowMatchFiniteDifferences) {
  for (Load load : {Load::coat_H0, Load::coat_area}) {
    Problem p = budding_problem(0.02);
    p.H0.H0 = 0.003;  // a background too, so that both ends of the tanh act
    const ScaledProblem sp = scale_problem(p, load);
    for (Where w : {Where::interior, Where::left_end})
      EXPECT_LT(jacobian_error(sp, w), 1e-7) << load_name(load);
  }
}

// The 1D bud at the 3D coat curvature h0 (1/nm), reached by continuation from the flat disk.
Solution bud(const Problem& p, double h0, double tolerance) {
  ContinuationOptions o;
  o.start = 0.0;
  o.stop = -h0;
  o.solve.tolerance = tolerance;
  const Curve c = trace_load(p, Load::coat_H0, o);
  EXPECT_TRUE(c.reached_stop) << c.reason;
  return solve_axisymmetric(with_load(p, Load::coat_H0, -h0), c.last, o.solve);
}

TEST(Budding, EnergyIsStationaryUnderTheCoatCurvatureAndTheArea) {
  // Two derivatives of the equilibrium energy E = Eb + frame work, by central differences,
  // against their closed forms at the solution (Hellmann-Feynman: only the explicit
  // dependence counts at a stationary point):
  //   dE/dc   = -2 int Q dH0/dc dA,  c the coat's H0 (1D sign), Q = kB (H - H0);
  //   dE/dA   = -tension (the area constraint's multiplier: the frame pulls with it).
  // A wrong frame-tension row, area row or sign of eta moves either by O(1).
  const double tol = 1e-7;
  const Problem p = budding_problem(0.016);
  const Solution s = bud(p, 0.016, tol);
  ASSERT_TRUE(s.converged) << s.reason;
  const auto energy = [&](const Problem& q) {
    const Solution t = solve_axisymmetric(q, s, {.tolerance = tol});
    EXPECT_TRUE(t.converged) << t.reason;
    return t.bending_energy + t.frame_work;
  };
  const double dc = 1e-6;
  const double dE_dc = (energy(with_load(p, Load::coat_H0, -0.016 + dc)) -
                        energy(with_load(p, Load::coat_H0, -0.016 - dc))) /
                       (2 * dc);
  double integral = 0.0;  // -2 int Q chi da, trapezoidal in a on the solution's mesh
  for (int i = 0; i + 1 < s.nodes; ++i) {
    const auto chi = [&](int k) {
      double H0, dH0;
      SpontaneousCurvature unit = p.H0;
      unit.coat_H0 = 1.0;
      spontaneous_curvature(unit, s.state(kArea, k), H0, dH0);
      return s.state(kQ, k) * H0;
    };
    integral -= (chi(i) + chi(i + 1)) * (s.state(kArea, i + 1) - s.state(kArea, i));
  }
  EXPECT_NEAR(dE_dc, integral, 1e-4 * std::abs(integral));
  Problem more = p, less = p;
  const double dA = 10.0;
  *more.area += dA;
  *less.area -= dA;
  const double dE_dA = (energy(more) - energy(less)) / (2 * dA);
  EXPECT_NEAR(dE_dA, -s.tension, 1e-6 * s.tension);
  std::printf("dE/dc %.8g (integral %.8g), dE/dA %.10g (tension %.10g)\n", dE_dc, integral,
              dE_dA, s.tension);
}

// h(0) of the linear (Monge) response of the sliding, tensed disk to H0(r) = h0 chi(r), the
// reference of the 3D budding tests: lap h - h / lambda^2 = -2 H0(r) + c, h(R) = h'(R) = 0,
// lambda^2 = kB / (2 gamma), by second-order differences on n intervals (c one more unknown).
double monge_height(double h0, double rc, double w, double kB, double gamma, double R, int n) {
  const double l2 = kB / (2.0 * gamma), d = R / n;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 2);
  const int c = n + 1;
  auto H0 = [&](int i) { return h0 * 0.5 * (1.0 - std::tanh((i * d - rc) / w)); };
  t.emplace_back(0, 0, -4.0 / (d * d) - 1.0 / l2);  // lap h = 4 (h1 - h0) / d^2 at r = 0
  t.emplace_back(0, 1, 4.0 / (d * d));
  t.emplace_back(0, c, -1.0);
  b[0] = -2.0 * H0(0);
  for (int i = 1; i < n; ++i) {
    const double r = i * d;
    t.emplace_back(i, i - 1, 1.0 / (d * d) - 1.0 / (2.0 * r * d));
    t.emplace_back(i, i, -2.0 / (d * d) - 1.0 / l2);
    t.emplace_back(i, i + 1, 1.0 / (d * d) + 1.0 / (2.0 * r * d));
    t.emplace_back(i, c, -1.0);
    b[i] = -2.0 * H0(i);
  }
  t.emplace_back(n, n, 1.0);
  t.emplace_back(c, n, 3.0 / (2.0 * d));
  t.emplace_back(c, n - 1, -4.0 / (2.0 * d));
  t.emplace_back(c, n - 2, 1.0 / (2.0 * d));
  Eigen::SparseMatrix<double> A(n + 2, n + 2);
  A.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(A);
  return lu.solve(b)[0];
}

TEST(Budding, SmallCoatCurvatureGivesTheMongeBud) {
  // At H0 = 1e-4 /nm the slope is below 1e-3: the nonlinear 1D bud and the linear response
  // differ by O(slope^2), the finite differences (Richardson over n = 4000, 8000) by < 1e-7.
  const double h0 = 1e-4;
  const double m4 = monge_height(h0, 80, 10, 320, 0.002, 400, 4000);
  const double m8 = monge_height(h0, 80, 10, 320, 0.002, 400, 8000);
  const double monge = (4.0 * m8 - m4) / 3.0;
  const Solution s = solve_axisymmetric(budding_problem(h0), {.tolerance = 1e-8});
  ASSERT_TRUE(s.converged) << s.reason;
  std::printf("h(0) at H0 = 1e-4: 1D %.8f nm, Monge %.8f nm (%+.1e)\n", s.z[0], monge,
              s.z[0] / monge - 1.0);
  EXPECT_NEAR(s.z[0], monge, 1e-5 * monge);
}

TEST(Budding, BudHeightAgainstH0AtThreeTolerances) {
  // The symmetric branch of cases/budding_h0.toml stepped in H0 by 0.002 /nm, each solve from
  // the last; the bud height at the 3D snapshots 0.008, 0.016, 0.020, 0.024 at three tolerances.
  const std::vector<double> report = {0.008, 0.016, 0.020, 0.024};
  std::vector<std::vector<double>> h(3);
  const double tolerances[3] = {1e-4, 1e-5, 1e-6};
  for (int t = 0; t < 3; ++t) {
    Solution s = solve_axisymmetric(budding_problem(0.0));
    for (int k = 1; k <= 12; ++k) {
      const double h0 = 0.002 * k;
      s = solve_axisymmetric(budding_problem(h0), s, {.tolerance = tolerances[t]});
      ASSERT_TRUE(s.converged) << s.reason << " at H0 " << h0;
      if (k == 4 || k == 8 || k == 10 || k == 12) h[t].push_back(s.z[0]);
    }
  }
  for (std::size_t i = 0; i < report.size(); ++i) {
    std::printf("H0 %.3f: bud height %.5f / %.5f / %.5f nm (tol 1e-4 / 1e-5 / 1e-6)\n",
                report[i], h[0][i], h[1][i], h[2][i]);
    EXPECT_NEAR(h[1][i], h[2][i], 1e-4 * h[2][i]);
    EXPECT_NEAR(h[0][i], h[2][i], 1e-3 * h[2][i]);
  }
  // The bud rises, then comes back down as the neck closes (the highest near H0 = 0.02).
  EXPECT_GT(h[2][1], h[2][0]);
  EXPECT_GT(h[2][2], h[2][1]);
  EXPECT_GT(h[2][2], h[2][3]);
}

std::string refused_key(const Problem& p, Load load) {
  try {
    validate_problem(p);
    validate_load(p, load);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

TEST(Budding, InvalidFrameTensionAreaAndCoatLoadAreNamed) {
  EXPECT_EQ(refused_key(budding_problem(0.01), Load::coat_H0), "");
  Problem held = budding_problem(0.01);
  held.outer.r = 400.0;  // a frame tension pulls only a rim that can move
  EXPECT_EQ(refused_key(held, Load::coat_H0), "outer.frame_tension");
  Problem negative = budding_problem(0.01);
  negative.outer.frame_tension = -0.002;
  EXPECT_EQ(refused_key(negative, Load::coat_H0), "outer.frame_tension");
  Problem no_area = budding_problem(0.01);
  no_area.area = 0.0;
  EXPECT_EQ(refused_key(no_area, Load::coat_H0), "area");
  Problem no_coat = budding_problem(0.01);
  no_coat.H0.coat_area = 0.0;
  EXPECT_EQ(refused_key(no_coat, Load::coat_area), "H0.coat_area");
}

}  // namespace
}  // namespace memshell::axisymmetric
