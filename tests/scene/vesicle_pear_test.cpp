// The prolate vesicle's up-down symmetry breaking (cases/vesicle_pear.toml,
// docs/stability.md "Prolate to pear"): spontaneous-curvature model at fixed area and
// reduced volume v = 0.8, H0 ramped. The symmetric prolate followed with plain Newton
// (inertia_control = false) loses stability to the pear mode (m = 0, odd in z) at
// c0* = 2 H0* R0 = 3.91 (the case's mesh refined once; an axisymmetric Ritz computation of
// the same model gives 3.88): the negative count goes 0 -> 1 and the critical point is located and classified
// as a bifurcation. The prolate stays up-down symmetric (skewness ~1e-7) on both sides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "run_test_helpers.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

namespace fs = std::filesystem;

TEST(VesiclePear, ProlateLosesUpDownSymmetryAtTheRitzSpontaneousCurvature) {
  // H0 = 0.06 (the start mesh's own, c0 = 1.82), then two steps around c0*: 0.12
  // (c0 = 3.65, stable) and 0.13 (3.95, one negative eigenvalue).
  const RunResult r = test::run_source_case(
      "vesicle_pear.toml", {"continuation.values=[0.06, 0.12, 0.13]", "output.formats=[]"},
      "vesicle_pear", "bifurcation");
  ASSERT_TRUE(r.converged);
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].negative_eigenvalues, 0);
  EXPECT_EQ(steps[1].negative_eigenvalues, 0);
  EXPECT_EQ(steps[2].negative_eigenvalues, 1);  // the pear mode, not degenerate (m = 0)
  // The followed branch is the symmetric prolate on both sides (measured <= 6e-6).
  for (const auto& s : steps) EXPECT_LT(std::abs(test::measure(s, "up_down")), 1e-4);

  // R0 = sqrt(A / 4 pi) of the start mesh (area held by the global constraint).
  const double R0 = std::sqrt(steps[0].area / (4.0 * M_PI));
  EXPECT_NEAR(R0, 15.19, 0.01);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points.front();
  EXPECT_EQ(cp.step, 2);
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_TRUE(cp.located);
  EXPECT_LT(cp.cosine, 1e-2);  // measured 9e-6 (a limit point has cosine ~1)
  const double c0 = 2.0 * cp.parameter * R0;
  std::printf("vesicle pear: H0* = %.6f /nm, c0* = %.4f, cosine %.2e, eigenvalue at 0.13 %.3e\n",
              cp.parameter, c0, cp.cosine, steps[2].smallest_eigenvalues.front());
  // Measured 3.913 here (H0* = 0.128766 /nm, the mesh gauge); Ritz 3.88 within 3 %.
  EXPECT_GT(c0, 3.80);
  EXPECT_LT(c0, 4.00);
  EXPECT_NEAR(c0, 3.88, 0.03 * 3.88);
  record_validation("pear bifurcation c0* = 2 H0* R0 at v = 0.8", 3.88, "axisymmetric Ritz",
                    c0, "prolate, refined once, 642 control points");
}

}  // namespace
}  // namespace memshell::scene
