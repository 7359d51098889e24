// Closed surfaces relax with default numerics, through the executable: a case names the
// geometry, the material and the constraints, and nothing of the in-plane scheme, the line
// search or the stabilisation. Then `memshell run` places the control points with the mesh
// gauge (summary.json in_plane) and Newton converges in a few quadratic iterations. The
// torus is the case that exited 3 under the shear stabilisation's defaults (300 iterations
// at relative residual 0.16).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_fixture.h"

namespace {

class Defaults : public memshell::test::CliTest {
 protected:
  Defaults() : CliTest("memshell_defaults_cli_test_", false) {}

  /// `memshell run` of the case text with the defaults: the log (stderr) and the summary.
  std::string run_defaults(const std::string& text) {
    const std::string case_file = write("case.toml", text);
    const memshell::test::CliResult r =
        run("run " + q(case_file) + " --out " + q(file("out")) + " --threads 1");
    code_ = r.code;
    const std::filesystem::path summary = dir_ / "out" / "summary.json";
    if (std::filesystem::exists(summary))
      summary_ = nlohmann::json::parse(memshell::test::read(summary));
    return r.out + r.err;
  }
  int code_ = -1;
  nlohmann::json summary_;
};

constexpr double kB = 20.0;

TEST_F(Defaults, TorusRelaxesToTheCliffordTorus) {
  // R = 2, r = 1 (24 x 12) at fixed area: the Willmore minimiser among tori is the
  // Clifford torus, r/R = 1/sqrt(2), with bending energy 2 pi^2 kB (w = kB H^2, kB = 2 kappa),
  // whatever the area.
  const std::string log = run_defaults(
      "[mesh]\ngenerator = \"torus\"\nR = 2.0\nr = 1.0\nn_major = 24\nn_minor = 12\n"
      "[material]\nkB = 20.0\n[constraints]\narea = \"global\"\n");
  ASSERT_EQ(code_, 0) << log;
  EXPECT_EQ(summary_["in_plane"], "gauge");
  const auto& last = summary_["final"];
  const double clifford = 2.0 * std::numbers::pi * std::numbers::pi * kB;
  const double bending = last["energy"]["bending"];
  std::printf("torus: E_bending = %.10g (2 pi^2 kB = %.10g, %+.2e relative), %d Newton "
              "iterations\n",
              bending, clifford, bending / clifford - 1.0, last["newton_iterations"].get<int>());
  EXPECT_NEAR(bending, clifford, 1e-3 * clifford);  // measured +4.6e-4 on this mesh
  EXPECT_LE(last["newton_iterations"].get<int>(), 25);
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
}

TEST_F(Defaults, EllipsoidRelaxesAtFixedAreaAndVolume) {
  // The 1.15 x 1 x 0.9 ellipsoid of cases/sphere_relax.toml at level 2: the minimum at its
  // reduced volume is a nearly spherical shape a little above 4 pi kB.
  const std::string log = run_defaults(
      "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\nscale = [1.15, 1.0, 0.9]\n"
      "[material]\nkB = 20.0\n[constraints]\narea = \"global\"\nvolume = \"fixed\"\n");
  ASSERT_EQ(code_, 0) << log;
  EXPECT_EQ(summary_["in_plane"], "gauge");
  const auto& last = summary_["final"];
  const double sphere = 4.0 * std::numbers::pi * kB;
  const double bending = last["energy"]["bending"];
  std::printf("ellipsoid: E_bending / 4 pi kB = %.8f, %d Newton iterations\n", bending / sphere,
              last["newton_iterations"].get<int>());
  EXPECT_GT(bending, sphere);
  EXPECT_LT(bending, 1.05 * sphere);
  EXPECT_LE(last["newton_iterations"].get<int>(), 12);
  EXPECT_EQ(last["negative_eigenvalues"], 0);  // a minimum on the gauge manifold
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
}

}  // namespace
