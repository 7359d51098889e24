// The symmetric branch of coat-driven budding, case (ii) (cases/budding_h0.toml in 1D), followed
// by pseudo-arc-length continuation in the coat's H0 from the flat disk through the closing
// neck: H0 never turns (no fold), and the neck narrows to a fraction of a nanometre before it
// widens again. Both are what the 3D fold is compared with (docs/axisymmetric.md, "Budding").
// bench_axisymmetric_budding prints the same path at three tolerances and two coat widths.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "memshell/axisymmetric/continuation.h"

namespace memshell::axisymmetric {
namespace {

constexpr double kPi = std::numbers::pi;

double neck_radius(const Solution& s) {
  int k = 1;
  while (k + 1 < s.nodes && s.r[k + 1] >= s.r[k]) ++k;
  double neck = INFINITY;
  for (int j = k; j + 1 < s.nodes; ++j) neck = std::min(neck, s.r[j]);
  return neck;
}

TEST(BuddingBranch, TheSymmetricBranchHasNoFoldInH0ThroughTheClosingNeck) {
  Problem p;
  p.kB = 320.0;
  p.H0.coat_area = kPi * 80.0 * 80.0;
  p.H0.coat_width = 10.0;
  p.H0.profile = SpontaneousCurvature::Profile::radius;
  p.inner.kind = End::Kind::pole;
  p.inner.psi = 0.0;
  p.outer.guess_r = 400.0;
  p.outer.z = 0.0;
  p.outer.psi = 0.0;
  p.outer.frame_tension = 0.002;
  p.area = kPi * 400.0 * 400.0;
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

}  // namespace
}  // namespace memshell::axisymmetric
