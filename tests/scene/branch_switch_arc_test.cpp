// Branch switching by arc length (a symmetric set-up that loses stability is
// detected at the right step and, on request, switched to the broken-symmetry branch):
// cases/vesicle_pear_branch.toml, the mirror-symmetric prolate (fixed area, v = 0.8) in H0.
// The path crosses the pear bifurcation with the count going 0 -> 1 and dp/ds keeping its
// sign; the crossing is located by re-solves and classified as a bifurcation; with
// branch_switch the path leaves along the pear mode (ArcLengthContinuation::switch_branch)
// and follows the pear branch, which runs back to lower H0 with one unstable mode
// (subcritical: docs/stability.md, where the imperfect branches fold at a distance
// ~ f^(2/3) from H0* = 0.129005). Without branch_switch the same path stays on the
// up-down-symmetric prolate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "memshell/core/error.h"
#include "scene/run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
namespace {

using test::measure;
using test::run_source_case;
namespace fs = std::filesystem;

/// The limit points (nm) of steps/step_NNNN.vtp of a run (the ascii Points array).
Eigen::MatrixX3d step_points(const fs::path& run, std::size_t step) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%04zu.vtp", step);
  std::ifstream in(run / "steps" / name);
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  const std::size_t at = t.find("Name=\"Points\"");
  EXPECT_NE(at, std::string::npos) << (run / "steps" / name);
  if (at == std::string::npos) return {};
  std::istringstream values(t.substr(t.find('>', at) + 1));
  std::vector<double> v;
  double x = 0.0;
  while (values >> x) v.push_back(x);
  Eigen::MatrixX3d p(static_cast<Eigen::Index>(v.size() / 3), 3);
  for (Eigen::Index i = 0; i < p.rows(); ++i)
    for (int c = 0; c < 3; ++c) p(i, c) = v[static_cast<std::size_t>(3 * i + c)];
  return p;
}

Eigen::MatrixX3d centred(const Eigen::MatrixX3d& p) { return p.rowwise() - p.colwise().mean(); }

/// The mirror z -> -z of the symmetric start as a vertex permutation (nearest image).
std::vector<int> mirror_permutation(const Eigen::MatrixX3d& start) {
  const Eigen::MatrixX3d d = centred(start);
  std::vector<int> perm(static_cast<std::size_t>(d.rows()));
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    const Eigen::RowVector3d image(d(i, 0), d(i, 1), -d(i, 2));
    Eigen::Index nearest = 0;
    (d.rowwise() - image).rowwise().squaredNorm().minCoeff(&nearest);
    perm[static_cast<std::size_t>(i)] = static_cast<int>(nearest);
  }
  return perm;
}

/// RMS over the points of the antisymmetric part (d - M d_perm) / 2 of the centred points
/// (nm): zero on the up-down symmetric prolate, growing with the pear (the odd amplitude
/// of docs/stability.md, tools/vesicle_pear_odd_amplitude.py).
double odd_amplitude(const Eigen::MatrixX3d& points, const std::vector<int>& perm) {
  const Eigen::MatrixX3d d = centred(points);
  double sum = 0.0;
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    Eigen::RowVector3d image = d.row(perm[static_cast<std::size_t>(i)]);
    image.z() = -image.z();
    sum += (0.5 * (d.row(i) - image)).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(d.rows()));
}

// H0* of this mesh and reference protocol: the crossing located on the symmetric run and
// the f^(2/3) extrapolation of the imperfect folds (docs/stability.md, "Sub- or
// supercritical": 0.1290054 and 0.12900).
constexpr double kCriticalH0 = 0.129005;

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
  // (subcritical), the up-down asymmetry growing from zero. The asymmetry is the odd
  // amplitude of the written limit points (odd_amplitude above); the vertex skewness
  // `up_down` is not monotone along the branch (docs/stability.md).
  const fs::path out = fs::temp_directory_path() / "memshell_branch_arc_switch";
  const Eigen::MatrixX3d start = step_points(out, 0);
  const std::vector<int> mirror = mirror_permutation(start);
  double previous_odd = odd_amplitude(step_points(out, first - 1), mirror);
  EXPECT_LT(previous_odd, 1e-3);  // nm: the prolate
  for (std::size_t k = first; k < steps.size(); ++k) {
    const double odd = odd_amplitude(step_points(out, k), mirror);
    EXPECT_LT(steps[k].residual, 1e-9) << "step " << k;
    EXPECT_EQ(steps[k].negative_eigenvalues, 1) << "step " << k;
    EXPECT_GT(odd, previous_odd) << "step " << k;
    if (k > first) {
      EXPECT_LT(measure(steps[k], "arc_dp_ds"), 0.0) << "step " << k;
    }
    previous_odd = odd;
  }
  EXPECT_GT(previous_odd, 0.05);  // nm, 50 x the prolate's bound above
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
