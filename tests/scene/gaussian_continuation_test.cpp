// A continuation in the Gaussian modulus (material.kG, the `kG` entry of
// continuation_parameters.h) on a closed vesicle: by Gauss–Bonnet ∫K dA = 4π on any closed
// surface of genus 0, so every step's Gaussian energy is 4π kG of that step and the shape
// (its bending energy, area, volume) does not move with kG.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "run_test_helpers.h"

namespace memshell::scene {
namespace {

const char* kVesicle = R"([case]
name = "gaussian_ramp"

[mesh]
generator = "icosphere"
radius = 10.0
level = 2
scale = [1.1, 1.0, 0.95]

[material]
kB = 20.0
kG = -10.0

[constraints]
area = "global"
volume = "fixed"

[continuation]
parameter = "material.kG"
values = [-10.0, -20.0, 5.0]

[solver]
tolerance = 1e-10
max_iterations = 100
)";

TEST(GaussianContinuation, EveryStepCosts4PiKGAndTheShapeStays) {
  const LoadedCase lc = load_case_from_string(kVesicle, "gaussian_ramp.toml");
  driver::RunSettings settings;
  settings.out_dir = test::fresh_dir("gaussian", "ramp");
  settings.threads = 1;
  const driver::RunResult r = driver::run_case(lc, settings, Log());
  ASSERT_TRUE(r.converged);
  const auto& steps = r.summary.steps;
  ASSERT_EQ(steps.size(), 3u);
  const std::vector<double> kG = {-10.0, -20.0, 5.0};
  const double four_pi = 4.0 * std::numbers::pi;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(steps[i].parameter, kG[i]);
    // The discrete Gauss–Bonnet of the Loop limit surface (its quadrature): 1.1e-6 measured.
    EXPECT_NEAR(steps[i].energy.gaussian, four_pi * kG[i], 1e-5 * four_pi * std::abs(kG[i]))
        << "step " << i;
    // The same surface at every step: the same ∫K dA (to the Newton tolerance; 1.6e-9
    // measured: the discrete term is not exactly stationary).
    EXPECT_NEAR(steps[i].energy.gaussian / kG[i], steps[0].energy.gaussian / kG[0],
                1e-7 * four_pi)
        << "step " << i;
    EXPECT_NEAR(steps[i].energy.bending, steps[0].energy.bending, 1e-9 * steps[0].energy.bending);
    EXPECT_NEAR(steps[i].area, steps[0].area, 1e-9 * steps[0].area);
  }
}

}  // namespace
}  // namespace memshell::scene
