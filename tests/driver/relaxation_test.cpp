// The relaxation service (driver/relaxation.h) on a small closed vesicle at fixed local area:
// the Uzawa passes meet the tolerance, and a failed pass is undone and retried with half the
// multiplier step until the step falls below 1/64.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "memshell/driver/relaxation.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/scene.h"
#include "memshell/solver/newton.h"

namespace memshell::driver {
namespace {

// Ellipsoid (icosphere level 2, 1 x 1 x 1.15) at fixed local area (pointwise J = 1) and
// fixed volume, with the previous-step stabilisation.
const char* kEllipsoid =
    "[case]\nname = \"ellipsoid_local\"\n"
    "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.0, 1.0, 1.15]\n"
    "[material]\nkB = 20.0\n[material.stabilisation]\nmu = 0.01\n"
    "[constraints]\narea = \"local\"\nlocal_area_form = \"pointwise\"\nvolume = \"fixed\"\n"
    "[output]\nformats = []\n";

struct Vesicle {
  model::LoadedCase lc = model::load_case_from_string(kEllipsoid, "ellipsoid.toml");
  mesh::TriangleMesh mesh = scene::build_case_mesh(lc.model, Log());
  scene::Scene scene{lc.model, mesh, {lc.model}, Log()};
  solver::NewtonSolver newton{scene.assembler()};
  assembly::State state = scene.initial_state();
  RelaxationLimits limits;
  Vesicle() {
    limits.stabilisation_passes = 7;
    limits.multiplier_updates = 30;
    limits.area_tolerance = lc.model.constraints.area_tolerance;
    limits.settled_residual = std::sqrt(newton.options().tolerance);
    // The ellipsoid's equilibrium at lambda = 0: J drifts from 1 by the penalty's give.
    const solver::NewtonResult r = newton.solve(state);
    EXPECT_TRUE(r.converged()) << r.message;
  }
};

TEST(Relaxation, UzawaPassesMeetTheAreaTolerance) {
  Vesicle v;
  const double before = v.scene.local_area_field()->error(v.state);
  ASSERT_GT(before, v.limits.area_tolerance) << "nothing to relax: the test needs a pass";
  v.limits.stabilisation_passes = 0;  // the multiplier passes alone
  Relaxation relaxation(v.scene, v.limits, Log(), StopToken());
  ASSERT_GT(relaxation.max_passes(), 0);
  const RelaxationReport r = relaxation.relax(0, v.state, Relaxation::fixed_parameter(v.newton));
  EXPECT_TRUE(r.relaxed) << (r.notes.empty() ? "" : r.notes.front());
  EXPECT_LE(r.area_error, v.limits.area_tolerance);
  EXPECT_EQ(r.area_error, v.scene.local_area_field()->error(v.state));
  EXPECT_GT(r.area_updates, 0);
  EXPECT_LE(r.area_updates, v.limits.multiplier_updates);
  EXPECT_EQ(r.rereferences, 0);
  EXPECT_EQ(r.passes, r.area_updates) << "one update per pass";
  ASSERT_TRUE(r.last.has_value());
  EXPECT_TRUE(r.last->converged());
  EXPECT_GT(std::abs(v.scene.local_area_field()->mean()), 0.0);
}

TEST(Relaxation, AFailedPassIsUndoneAndRetriedWithHalfTheMultiplierStep) {
  Vesicle v;
  ASSERT_GT(v.scene.local_area_field()->error(v.state), v.limits.area_tolerance);
  const assembly::State start = v.state;
  const std::vector<double> lambda0 = v.scene.local_area_field()->values();
  Relaxation relaxation(v.scene, v.limits, Log(), StopToken());
  // The first pass re-references and updates; every re-solve fails (after moving the state,
  // as a diverging Newton would), the retries update only: record the
  // multiplier field each attempt is made with.
  std::vector<std::vector<double>> tried;
  int restores = 0;
  solver::RelaxationPasses failing;
  failing.solve = [&](assembly::State& s) {
    tried.push_back(v.scene.local_area_field()->values());
    s.x.array() += 1.0;
    solver::PassSolve out;
    out.result.message = "diverged";
    return out;
  };
  failing.restore = [&](assembly::State&) { ++restores; };
  const RelaxationReport r = relaxation.relax(3, v.state, failing);
  // Damping 1, 1/2, ..., 1/64: seven attempts, the eighth would be below 1/64.
  ASSERT_EQ(tried.size(), 7u);
  EXPECT_EQ(restores, 7);
  EXPECT_FALSE(r.relaxed);
  EXPECT_EQ(r.passes, 0);
  EXPECT_EQ(r.area_updates, 0);
  EXPECT_EQ(r.rereferences, 0);
  ASSERT_FALSE(r.notes.empty());
  EXPECT_NE(r.notes.front().find("did not converge (diverged)"), std::string::npos) << r.notes.front();
  EXPECT_NE(r.notes.front().find("step 3"), std::string::npos) << r.notes.front();
  // The point, its reference configuration and the multipliers are those before the passes.
  EXPECT_EQ((v.state.x - start.x).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((v.state.X - start.X).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(v.scene.local_area_field()->values(), lambda0);
  // Each retry takes half the step of the one before: lambda_k - lambda_0 = 2^-k (full step).
  double full = 0.0;
  std::size_t q_max = 0;
  for (std::size_t q = 0; q < lambda0.size(); ++q)
    if (std::abs(tried[0][q] - lambda0[q]) > full) {
      full = std::abs(tried[0][q] - lambda0[q]);
      q_max = q;
    }
  ASSERT_GT(full, 0.0);
  for (std::size_t k = 1; k < tried.size(); ++k)
    EXPECT_NEAR(tried[k][q_max] - lambda0[q_max],
                std::ldexp(tried[0][q_max] - lambda0[q_max], -static_cast<int>(k)),
                1e-12 * full)
        << "attempt " << k;
}

}  // namespace
}  // namespace memshell::driver
