// Branch switching by arc length (a symmetric set-up that loses stability is
// detected at the right step and, on request, switched to the broken-symmetry branch):
// cases/vesicle_pear_branch.toml, the mirror-symmetric prolate (fixed area, v = 0.8) in H0.
// The path crosses the pear bifurcation with the count going 0 -> 1 and dp/ds keeping its
// sign; the crossing is located by re-solves and classified as a bifurcation; with
// branch_switch the path leaves along the pear mode (ArcLengthContinuation::switch_branch)
// and follows the pear branch, which runs back to lower H0 with one unstable mode
// (subcritical: docs/stability.md, where the imperfect branches fold at a distance
// ~ f^(2/3) from H0* = 0.128734). Without branch_switch the same path stays on the
// up-down-symmetric prolate.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
namespace {

using test::measure;
using test::run_source_case;

// H0* of this mesh and reference protocol: the fold of the symmetric case's own tiny
// imperfection, and the f^(2/3) extrapolation of the imperfect folds (docs/stability.md,
// "Sub- or supercritical": 0.1287344 and 0.12874).
constexpr double kCriticalH0 = 0.128734;

TEST(ArcLengthBranchSwitch, PearBifurcationIsLocatedAndThePathFollowsThePearBranch) {
  const RunResult r = run_source_case("vesicle_pear_branch.toml",
                                      {"continuation.arc_length.max_steps=22", "solver.eigenvalues=3"},
                                      "branch_arc", "switch");
  ASSERT_EQ(r.summary.status, "converged") << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 23u);

  // The crossing: one bifurcation, located by re-solves, at H0*.
  ASSERT_GE(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points.front();
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_TRUE(cp.located);
  EXPECT_LT(cp.cosine, 1e-3);
  EXPECT_NEAR(cp.parameter, kCriticalH0, 2e-5);

  // Before the switch: the symmetric prolate (stable before H0*, one negative after).
  std::size_t first = steps.size();
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (measure(steps[k], "branch") > 0.5) {
      first = k;
      break;
    }
    EXPECT_LT(std::abs(measure(steps[k], "up_down")), 2e-5) << "step " << k;
    EXPECT_EQ(steps[k].negative_eigenvalues, steps[k].parameter < cp.parameter ? 0 : 1)
        << "step " << k;
  }
  ASSERT_GE(first, 2u);
  ASSERT_LT(first + 15, steps.size()) << "no switch, or too late";
  EXPECT_EQ(cp.step, static_cast<int>(first) - 1);  // detected at the step that crossed

  // On the pear branch: equilibria with one unstable mode, running back below H0*
  // (subcritical), the up-down asymmetry growing from zero.
  double previous_skew = 0.0;
  for (std::size_t k = first; k < steps.size(); ++k) {
    const double skew = std::abs(measure(steps[k], "up_down"));
    EXPECT_LT(steps[k].residual, 1e-9) << "step " << k;
    EXPECT_EQ(steps[k].negative_eigenvalues, 1) << "step " << k;
    EXPECT_GT(skew, previous_skew) << "step " << k;
    if (k > first) {
      EXPECT_LT(measure(steps[k], "arc_dp_ds"), 0.0) << "step " << k;
    }
    previous_skew = skew;
  }
  EXPECT_GT(previous_skew, 1e-3);  // 100 x the prolate's bound above
  EXPECT_LT(steps.back().parameter, cp.parameter);
  EXPECT_LT(steps.back().parameter, steps[first].parameter);
}

TEST(ArcLengthBranchSwitch, WithoutTheRequestThePathStaysOnTheSymmetricBranch) {
  const RunResult r =
      run_source_case("vesicle_pear_branch.toml",
                      {"continuation.branch_switch=false", "continuation.arc_length.max_steps=4",
                       "solver.eigenvalues=3"},
                      "branch_arc", "stay");
  ASSERT_EQ(r.summary.status, "converged") << r.summary.reason;
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 5u);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  EXPECT_EQ(r.summary.critical_points[0].type, "bifurcation");
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_LT(std::abs(measure(steps[k], "up_down")), 2e-5) << "step " << k;
    EXPECT_GT(measure(steps[k], "arc_dp_ds"), 0.5) << "step " << k;  // on through H0*
  }
  EXPECT_EQ(steps.back().negative_eigenvalues, 1);
  EXPECT_GT(steps.back().parameter, kCriticalH0 + 1e-3);
}

TEST(ArcLengthBranchSwitch, NeedsTheEigenAnalysisAndSaysSo) {
  const std::string file =
      (std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / "vesicle_pear_branch.toml").string();
  for (const std::string set : {"solver.eigenvalues=0", "solver.stability=false"}) {
    try {
      load_case(file, {set});
      ADD_FAILURE() << "no InputError with " << set;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), "continuation.branch_switch") << e.what();
      EXPECT_EQ(e.file(), file);
      EXPECT_GT(e.line(), 0);
      EXPECT_NE(std::string(e.what()).find("solver.eigenvalues"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace memshell::scene
