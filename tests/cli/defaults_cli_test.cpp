// Closed surfaces relax with default numerics, through the executable: a case names the
// geometry, the material and the constraints, and nothing of the in-plane scheme, the line
// search or the stabilisation. Then `memshell run` places the control points with the mesh
// gauge (summary.json in_plane) and Newton converges in a few quadratic iterations. The
// torus is the case that exited 3 under the shear stabilisation's defaults (300 iterations
// at relative residual 0.16).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct RunOutput {
  int exit_code = -1;
  std::string log;
  nlohmann::json summary;
};

/// `memshell run` of the case text with the defaults; the summary if one was written.
RunOutput run_defaults(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("memshell_defaults_cli_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  const std::string cmd = std::string("\"") + MEMSHELL_EXE + "\" run \"" +
                          (dir / "case.toml").string() + "\" --out \"" + (dir / "out").string() +
                          "\" --threads 1 > \"" + (dir / "log").string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  RunOutput r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.log = read(dir / "log");
  if (fs::exists(dir / "out" / "summary.json"))
    r.summary = nlohmann::json::parse(read(dir / "out" / "summary.json"));
  return r;
}

constexpr double kB = 20.0;

TEST(Defaults, TorusRelaxesToTheCliffordTorus) {
  // R = 2, r = 1 (24 x 12) at fixed area: the Willmore minimiser among tori is the
  // Clifford torus, r/R = 1/sqrt(2), with bending energy 2 pi^2 kB (w = kB H^2, kB = 2 kappa),
  // whatever the area.
  const RunOutput r = run_defaults("torus",
                             "[mesh]\ngenerator = \"torus\"\nR = 2.0\nr = 1.0\nn_major = 24\n"
                             "n_minor = 12\n[material]\nkB = 20.0\n"
                             "[constraints]\narea = \"global\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.log;
  EXPECT_EQ(r.summary["in_plane"], "gauge");
  const auto& last = r.summary["final"];
  const double clifford = 2.0 * std::numbers::pi * std::numbers::pi * kB;
  const double bending = last["energy"]["bending"];
  std::printf("torus: E_bending = %.10g (2 pi^2 kB = %.10g, %+.2e relative), %d Newton "
              "iterations\n",
              bending, clifford, bending / clifford - 1.0, last["newton_iterations"].get<int>());
  EXPECT_NEAR(bending, clifford, 1e-3 * clifford);  // measured +4.6e-4 on this mesh
  EXPECT_LE(last["newton_iterations"].get<int>(), 25);
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

TEST(Defaults, EllipsoidRelaxesAtFixedAreaAndVolume) {
  // The 1.15 x 1 x 0.9 ellipsoid of cases/sphere_relax.toml at level 2: the minimum at its
  // reduced volume is a nearly spherical shape a little above 4 pi kB.
  const RunOutput r = run_defaults("ellipsoid",
                             "[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 2\n"
                             "scale = [1.15, 1.0, 0.9]\n[material]\nkB = 20.0\n"
                             "[constraints]\narea = \"global\"\nvolume = \"fixed\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.log;
  EXPECT_EQ(r.summary["in_plane"], "gauge");
  const auto& last = r.summary["final"];
  const double sphere = 4.0 * std::numbers::pi * kB;
  const double bending = last["energy"]["bending"];
  std::printf("ellipsoid: E_bending / 4 pi kB = %.8f, %d Newton iterations\n", bending / sphere,
              last["newton_iterations"].get<int>());
  EXPECT_GT(bending, sphere);
  EXPECT_LT(bending, 1.05 * sphere);
  EXPECT_LE(last["newton_iterations"].get<int>(), 12);
  EXPECT_EQ(last["negative_eigenvalues"], 0);  // a minimum on the gauge manifold
  EXPECT_EQ(r.log.find("warning"), std::string::npos) << r.log;
}

}  // namespace
