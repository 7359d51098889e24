// Stability end to end (docs/stability.md): the sphere of cases/sphere_pressure_buckling.toml
// loses stability to its five l = 2 modes at p_c = -6 kB / R^3 (Ou-Yang & Helfrich 1987);
// the run reports the negative count per step, the smallest eigenvalues, and the critical
// point located inside the step and classified as a bifurcation; output.modes writes the
// modes as point data.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "memshell/scene/case_file.h"
#include "memshell/driver/run_case.h"
#include "scene/run_test_helpers.h"
#include "support/validation_record.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

namespace fs = std::filesystem;

TEST(Stability, SphereUnderPressureBifurcatesAtTheOuYangHelfrichPressure) {
  // With the shear stabilisation (update = "full"); the default, the mesh gauge, is the next
  // test. Level 1 (42 vertices): one second; the level-2 case gives -0.12016.
  const RunResult r = test::run_source_case(
      "sphere_pressure_buckling.toml",
      {"mesh.level=1", "continuation.values=[0.0, -0.1, -0.15]", "solver.update=\"full\""},
      "stability_test", "sphere");
  ASSERT_TRUE(r.converged);
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].negative_eigenvalues, 0);
  EXPECT_EQ(steps[1].negative_eigenvalues, 0);
  EXPECT_EQ(steps[2].negative_eigenvalues, 5);  // the l = 2 quintet, degenerate on the icosphere
  // The count of the Hessian the eigenvalues come from (after the stabilisation's
  // re-reference) is computed on its own and agrees here: no mode is near zero.
  for (std::size_t k = 0; k < steps.size(); ++k)
    EXPECT_EQ(test::measure(steps[k], "negative_rereferenced"),
              static_cast<double>(steps[k].negative_eigenvalues.value_or(-2)))
        << "step " << k;
  for (const auto& s : steps) {
    ASSERT_EQ(s.smallest_eigenvalues.size(), 3u);
    EXPECT_EQ(s.min_eigenvalue, s.smallest_eigenvalues.front());
  }
  EXPECT_GT(steps[1].smallest_eigenvalues[0], 0.0);
  // Past p_c the three smallest are three of the five l = 2 eigenvalues (nearly degenerate:
  // the fixed rigid-body dofs and the Euclidean dof metric split them by ~3 % at level 1).
  const auto& last = steps[2].smallest_eigenvalues;
  EXPECT_LT(last[0], 0.0);
  EXPECT_NEAR(last[2], last[0], 0.05 * std::abs(last[0]));

  const double kB = 20.0, R = 10.0, p_c = -6.0 * kB / (R * R * R);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points.front();
  EXPECT_EQ(cp.step, 2);
  EXPECT_TRUE(cp.located);
  EXPECT_EQ(cp.type, "bifurcation");
  EXPECT_LT(cp.cosine, 1e-3);
  EXPECT_NEAR(cp.parameter, p_c, 0.01 * std::abs(p_c));  // measured -0.12054 at level 1
  record_validation("sphere buckling pressure, stabilisation (pN/nm²)", p_c, "−6 kB/R³",
                    cp.parameter, "icosphere level 1, 42 vertices");

  // The modes as point data, scaled to largest component 1.
  std::ifstream in(fs::temp_directory_path() / "memshell_stability_test_sphere" / "steps" /
                   "step_0002.vtp");
  std::stringstream text;
  text << in.rdbuf();
  for (const char* name : {"mode_0", "mode_1", "mode_2"})
    EXPECT_NE(text.str().find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
}

TEST(Stability, SphereUnderPressureBifurcatesOnTheGaugeManifold) {
  // The same buckling with the default in-plane scheme, the mesh gauge: the start is a
  // symmetric icosphere in gauge, where three combinations of the rows are dependent (the
  // bordered matrix is singular without its -delta diagonal: mesh_gauge.h), and the
  // critical point is located by re-solves analysed on the gauge manifold.
  const RunResult r = test::run_source_case(
      "sphere_pressure_buckling.toml", {"mesh.level=1", "continuation.values=[0.0, -0.1, -0.15]"},
      "stability_test", "sphere_gauge");
  ASSERT_EQ(r.summary.in_plane, "gauge");
  ASSERT_TRUE(r.converged);
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 3u);
  // At p = 0 the bending energy is scale invariant and a dilation keeps the gauge, so the
  // bordered Hessian itself is singular there and the count may come out unknown (the
  // stabilisation's reference breaks that invariance); under pressure it is not.
  EXPECT_NE(steps[0].negative_eigenvalues.value_or(0), 1);
  EXPECT_EQ(steps[1].negative_eigenvalues, 0);
  EXPECT_EQ(steps[2].negative_eigenvalues, 5);  // the l = 2 quintet
  for (const auto& s : steps) EXPECT_LE(s.newton_iterations, 6);
  const double kB = 20.0, R = 10.0, p_c = -6.0 * kB / (R * R * R);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  const auto& cp = r.summary.critical_points.front();
  EXPECT_TRUE(cp.located);
  EXPECT_EQ(cp.type, "bifurcation");
  // Measured -0.12336 at level 1 (-0.120369 at level 2; the stabilisation: -0.120158 there).
  EXPECT_NEAR(cp.parameter, p_c, 0.04 * std::abs(p_c));
  record_validation("sphere buckling pressure, mesh gauge (pN/nm²)", p_c, "−6 kB/R³",
                    cp.parameter, "icosphere level 1, 42 vertices");
}

TEST(Stability, BranchSwitchWithoutAStableNeighbourStaysOnTheSymmetricBranch) {
  // Under pressure control the sphere's l = 2 buckling has no nearby stable state (the
  // vesicle would deflate all the way): the perturbed re-solve with inertia control fails
  // both ways, the run warns and continues on the symmetric (unstable) branch.
  const LoadedCase lc = load_case(std::string(MEMSHELL_SOURCE_DIR) +
                                      "/cases/sphere_pressure_buckling.toml",
                                  {"mesh.level=1", "continuation.values=[0.0, -0.1, -0.15]",
                                   "continuation.branch_switch=true", "solver.max_iterations=15",
                                   "output.modes=false"});
  RunSettings settings;
  settings.out_dir = fs::temp_directory_path() / "memshell_stability_test_switch";
  fs::remove_all(settings.out_dir);
  settings.threads = 1;
  const RunResult r = run_case(lc, settings, Log());
  ASSERT_TRUE(r.converged);
  ASSERT_EQ(r.summary.steps.size(), 3u);
  EXPECT_EQ(r.summary.steps[2].negative_eigenvalues, 5);
  ASSERT_EQ(r.summary.critical_points.size(), 1u);
  EXPECT_EQ(r.summary.critical_points[0].type, "bifurcation");
}

}  // namespace
}  // namespace memshell::scene
