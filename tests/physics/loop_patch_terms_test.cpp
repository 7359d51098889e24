// Derivative tests of the curvature-dependent terms on real Loop patches: a regular patch
// (valence 6, 12 box splines) and irregular ones (valence 3, 4, 5, 8: exact evaluation),
// curved reference and current configurations, the default 6-point triangle rule.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/quadrature.h"
#include "memshell/physics/area.h"
#include "memshell/physics/bending.h"
#include "memshell/physics/gaussian.h"
#include "memshell/physics/local_area.h"
#include "memshell/physics/shear_stabilisation.h"
#include "memshell/physics/volume.h"
#include "loop_patch.h"
#include "synthetic_element.h"

namespace memshell::physics {
namespace {

TEST(LoopPatchTerms, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(61);
  std::vector<std::unique_ptr<Term>> terms;
  terms.push_back(std::make_unique<BendingTerm>(QuadratureField(2.0), QuadratureField(0.3)));
  terms.push_back(std::make_unique<BendingTerm>(
      QuadratureField::from_values({{1, 2, 3, 4, 5, 6}}),
      QuadratureField::from_values({{0.1, 0.2, -0.3, 0.0, 0.5, 0.2}})));
  terms.push_back(std::make_unique<GaussianTerm>(-1.5));
  terms.push_back(std::make_unique<AreaTerm>());
  terms.push_back(std::make_unique<VolumeTerm>());
  terms.push_back(std::make_unique<LocalAreaTerm>(5.0, QuadratureField(0.2)));
  terms.push_back(std::make_unique<ShearStabilisationTerm>(0.1));
  for (int n : {6, 3, 4, 5, 8}) {
    const auto basis = testing::loop_patch_basis(n);
    const Eigen::MatrixX3d X = testing::loop_patch_points(n, &rng, 0.05);
    const Eigen::MatrixX3d x = X + 0.15 * Eigen::MatrixX3d::Random(n + 6, 3);
    for (const auto& t : terms) {
      const auto err = testing::fd_check(*t, basis, X, x, 1e-6);
      std::printf("[fd] loop valence %d %-25s gradient %.2e  hessian %.2e\n", n, t->name().c_str(),
                  err.gradient, err.hessian);
      EXPECT_LT(err.gradient, 1e-6) << t->name() << " valence " << n;
      EXPECT_LT(err.hessian, 1e-6) << t->name() << " valence " << n;
      EXPECT_EQ(err.symmetry, 0.0);
    }
  }
}

}  // namespace
}  // namespace memshell::physics
