// The symmetric branch of coat-driven budding, case (ii) (cases/budding_h0.toml in 1D), followed
// by pseudo-arc-length continuation in the coat's H0 from the flat disk through the closing
// neck: H0 never turns (no fold), and the neck narrows to a fraction of a nanometre before it
// widens again. Both are what the 3D fold is compared with (docs/axisymmetric.md, "Budding").
// Case (i) (cases/budding_area.toml, the coat's area grown at H0 = 0.02 /nm): the neck closes
// at r_c = 111.62 nm, where the branch ends (a pinch-off, no fold before it); at ten times the
// case's tension the same branch folds twice (a snap-through) before its neck closes.
// bench_axisymmetric_budding prints the same path at three tolerances and two coat widths.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "memshell/axisymmetric/continuation.h"
#include "memshell/axisymmetric/measures.h"

namespace memshell::axisymmetric {
namespace {

constexpr double kPi = std::numbers::pi;

// cases/budding_area.toml: H0 = 0.02 /nm in a coat of reference radius r_c (10 nm tanh edge),
// the rim sliding in under the frame tension gamma.
Problem coat_area_problem(double gamma) {
  Problem p;
  p.kB = 320.0;
  p.H0.coat_H0 = -0.02;  // the 1D normal: -H0
  p.H0.coat_area = kPi * 25.231 * 25.231;
  p.H0.coat_width = 10.0;
  p.H0.profile = SpontaneousCurvature::Profile::radius;
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.0;
  p.outer.guess_r = 400.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  p.outer.frame_tension = gamma;
  p.area = kPi * 400.0 * 400.0;
  return p;
}

// cases/budding_h0.toml: the coat of radius 80 nm, its H0 ramped from 0.
TEST(BuddingBranch, TheSymmetricBranchHasNoFoldInH0ThroughTheClosingNeck) {
  Problem p = coat_area_problem(0.002);
  p.H0.coat_H0 = 0.0;
  p.H0.coat_area = kPi * 80.0 * 80.0;
  ContinuationOptions o;
  o.start = 0.0;
  o.stop = -0.031;  // the 1D normal: -H0
  o.solve.tolerance = 1e-4;
  o.max_step = 2.0;
  o.max_points = 400;
  o.keep_solutions = true;
  const Curve c = trace_load(p, Load::coat_H0, o);
  ASSERT_TRUE(c.reached_stop) << c.reason;
  EXPECT_TRUE(c.limit_points.empty());
  double narrowest = INFINITY, at = 0.0;
  for (std::size_t i = 1; i < c.points.size(); ++i) {
    EXPECT_LT(c.points[i].load, c.points[i - 1].load) << "H0 turns at point " << i;
    const double n = neck_radius(c.solutions[i]);
    if (n < narrowest) narrowest = n, at = -c.points[i].load;
  }
  std::printf("%zu points, narrowest neck %.4f nm at H0 = %.6f /nm\n", c.points.size(), narrowest,
              at);
  // Measured: 0.2367 nm at H0 = 0.030417 (tolerances 1e-4 and 1e-5 agree to 1e-4 nm).
  EXPECT_LT(narrowest, 0.5);
  EXPECT_NEAR(at, 0.0304, 5e-4);
}


double coat_radius(double area) { return std::sqrt(area / kPi); }

TEST(BuddingBranch, TheCoatAreaBranchEndsWhereTheNeckCloses) {
  ContinuationOptions o;
  o.start = kPi * 25.231 * 25.231;
  o.stop = kPi * 133.512 * 133.512;  // the case's last value, beyond the pinch
  o.solve.tolerance = 1e-4;
  o.max_step = 2.0;
  o.max_points = 200;
  o.pinch_radius = 0.04;  // what `memshell run --axisymmetric` uses: 1e-4 of the disk radius
  const Curve c = trace_load(coat_area_problem(0.002), Load::coat_area, o);
  ASSERT_TRUE(c.pinched) << c.reason;
  EXPECT_FALSE(c.reached_stop);
  EXPECT_TRUE(c.limit_points.empty());
  for (std::size_t i = 1; i < c.points.size(); ++i)
    EXPECT_GT(c.points[i].load, c.points[i - 1].load) << "the coat area turns at point " << i;
  const CurvePoint& last = c.points.back();
  std::printf("%zu points; neck %.4g nm at r_c = %.5f nm (bud %.3f nm), closed at %.5f nm\n",
              c.points.size(), last.neck_radius, coat_radius(last.load), last.inner_height,
              coat_radius(c.pinch_load));
  // Measured: closed at 111.6268 nm by extrapolation from 0.04 nm; the path followed further
  // (to a neck of 3e-5 nm) gives 111.6236 nm, with the bud 173.5 nm high.
  EXPECT_LT(last.neck_radius, 0.04);
  EXPECT_NEAR(coat_radius(c.pinch_load), 111.62, 0.03);
  EXPECT_NEAR(last.inner_height, 173.6, 0.5);
}

TEST(BuddingBranch, TheCoatAreaBranchFoldsTwiceAtTenTimesTheTension) {
  ContinuationOptions o;
  o.start = kPi * 25.231 * 25.231;
  o.stop = kPi * 90.0 * 90.0;
  o.solve.tolerance = 1e-4;
  o.max_step = 2.0;
  o.max_points = 200;
  o.pinch_radius = 0.04;
  o.keep_solutions = true;
  const Curve c = trace_load(coat_area_problem(0.02), Load::coat_area, o);
  ASSERT_TRUE(c.reached_stop) << c.reason;
  ASSERT_EQ(c.limit_points.size(), 2u);
  const double upper = coat_radius(c.points[c.limit_points[0]].load);
  const double lower = coat_radius(c.points[c.limit_points[1]].load);
  std::printf("%zu points; folds at r_c = %.4f and %.4f nm (sampled points)\n", c.points.size(),
              upper, lower);
  // Measured (the sampled turning points, tolerance 1e-4): 81.98 and 77.07 nm.
  EXPECT_NEAR(upper, 81.98, 0.3);
  EXPECT_NEAR(lower, 77.07, 0.3);
  // Between the folds the bud keeps rising while the coat shrinks: the same area, three shapes.
  for (int i = c.limit_points[0] + 1; i <= c.limit_points[1]; ++i)
    EXPECT_LT(c.points[i].load, c.points[i - 1].load) << i;
  EXPECT_GT(c.points[c.limit_points[1]].inner_height, c.points[c.limit_points[0]].inner_height);
}

}  // namespace
}  // namespace memshell::axisymmetric
