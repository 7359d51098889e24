// The bud's snap-through followed through its limit points by pseudo-arc-length continuation
// with local area (cases/budding_snap_arc.toml, docs/tutorials/budding.md "The snap-through by arc length").
// Case (ii) (coat radius 80 nm, H0 ramped) on the coarsest disk that shows the whole S
// (40 -> 100 nm, 1443 dofs; the neck is not resolved there, so the fold's H0 is this mesh's,
// 0.0311 against 0.0283 on the 16 -> 64 nm disk): the stable bud ends at a fold (inertia
// 0 -> 1), the unstable branch runs back to a second fold (1 -> 0), and a lower, more
// curved bud continues stable. Load stepping must jump across there. About 3 min on one core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
namespace {

using test::measure;
using test::run_source_case;

TEST(BuddingSnapArc, TheClosingNeckFoldsAndTheBudSnapsToALowerBranch) {
  const RunResult r = run_source_case(
      "budding_snap_arc.toml",
      {"mesh.edge_length=40.0", "mesh.edge_length_outer=100.0", "material.H0_field.width=20.0",
       "output.formats=[]", "continuation.stop=0.0312", "continuation.arc_length.max_steps=60",
       "continuation.arc_length.initial_step=0.008", "continuation.arc_length.max_step=0.008"},
      "budding_snap", "arc");
  ASSERT_EQ(r.summary.status, "converged") << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_GE(steps.size(), 50u);

  // The limit points: the S's upper fold is the one at the largest H0, its lower fold the
  // next one (before them a wiggle of the path at H0 = 0.03068 turns twice within 1.3e-5).
  std::vector<output::CriticalPointRecord> folds;
  for (const auto& cp : r.summary.critical_points)
    if (cp.type == "limit_point") folds.push_back(cp);
  ASSERT_GE(folds.size(), 2u);
  const auto top = std::max_element(folds.begin(), folds.end(), [](const auto& a, const auto& b) {
    return a.parameter < b.parameter;
  });
  ASSERT_TRUE(top + 1 != folds.end()) << "no fold after the upper one";
  const auto& upper = *top;
  const auto& lower = *(top + 1);
  // Measured with the ring quadrature at the disk's extraordinary vertices (one rule per
  // face gave 0.0311464 and 0.0307622: the folds are sensitive to the discretisation).
  EXPECT_NEAR(upper.parameter, 0.031062, 5e-5);  // measured 0.0310622
  EXPECT_NEAR(lower.parameter, 0.030417, 5e-5);  // measured 0.0304170
  EXPECT_GT(upper.parameter - lower.parameter, 2e-4);
  ASSERT_LT(static_cast<std::size_t>(lower.step), steps.size() - 1);  // not at the end point

  // Stable before the first fold, one unstable mode between the folds, stable after.
  const auto negative = [&](std::size_t k) { return steps[k].negative_eigenvalues.value_or(-1); };
  const std::size_t k1 = static_cast<std::size_t>(upper.step), k2 = static_cast<std::size_t>(lower.step);
  EXPECT_EQ(negative(k1 - 2), 0);
  for (std::size_t k = k1 + 1; k + 1 < k2; ++k) EXPECT_EQ(negative(k), 1) << "step " << k;
  for (std::size_t k = k2 + 1; k < steps.size(); ++k) EXPECT_EQ(negative(k), 0) << "step " << k;

  // The bud jumps down: lower at equal H0 on the branch after the second fold.
  EXPECT_GT(measure(steps[k1], "bud_height"), 205.0);  // measured 207.5 nm
  EXPECT_LT(measure(steps.back(), "bud_height"), measure(steps[k1], "bud_height") - 5.0);

  // The paper's model holds on every point: J = 1 and the coat keeps its area.
  for (std::size_t k = 1; k < steps.size(); ++k) {
    EXPECT_LT(measure(steps[k], "local_area_error"), 1e-6) << "step " << k;
    EXPECT_NEAR(measure(steps[k], "coat_area"), 21147.0, 0.015 * 21147.0) << "step " << k;
  }
}

}  // namespace
}  // namespace memshell::scene
