// [mesh] flips / jitter / seed: a distorted mesh from a case file is the mesh of the same
// generator spec (`memshell mesh info "disk:...,flips=..,jitter=..,seed=.."`), bad values are
// InputErrors naming the key, and the stress suite's worst disk (tools/stress, mesh_v3_v12:
// a valence-12 vertex next to a valence-3 one, a cap and needles) still converges under the
// demo's load, close to the undistorted hex disk (docs/stability.md, "Stiff and extreme cases").
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "run_test_helpers.h"

namespace memshell::scene {

using driver::RunResult;
using driver::RunSettings;
using driver::run_case;
namespace {

std::string disk_case(const std::string& extra) {
  return R"([mesh]
generator = "disk"
radius = 80.0
edge_length = 20.0
)" + extra +
         R"(
[material]
kB = 40.0
)";
}

TEST(DistortedMeshCase, FlipsAndJitterGiveTheGeneratorSpecsMesh) {
  const LoadedCase lc =
      load_case_from_string(disk_case("flips = 1.0\njitter = 0.45\nseed = 3\n"), "t.toml");
  const mesh::TriangleMesh m = build_case_mesh(lc.model, Log());
  const mesh::TriangleMesh g = mesh::generate_mesh("disk:R=80,h=20,flips=1,jitter=0.45,seed=3");
  ASSERT_EQ(m.vertex_count(), g.vertex_count());
  ASSERT_EQ(m.face_count(), g.face_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_EQ(m.positions[m.vertex(i)], g.positions[g.vertex(i)]);
  for (std::size_t f = 0; f < m.face_count(); ++f)
    EXPECT_EQ(m.faces[m.face(f)], g.faces[g.face(f)]);
  // ... and it is distorted: the undistorted disk differs in its faces and positions.
  const mesh::TriangleMesh plain =
      build_case_mesh(load_case_from_string(disk_case(""), "t.toml").model, Log());
  ASSERT_EQ(plain.vertex_count(), m.vertex_count());
  int moved = 0, changed = 0;
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    moved += (m.positions[m.vertex(i)] - plain.positions[plain.vertex(i)]).norm() > 1e-9;
  for (std::size_t f = 0; f < m.face_count(); ++f)
    changed += m.faces[m.face(f)] != plain.faces[plain.face(f)];
  EXPECT_GT(moved, 10);
  EXPECT_GT(changed, 10);
}

std::string error_key(const std::string& extra) {
  try {
    load_case_from_string(disk_case(extra), "test.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.toml");
    return e.key();
  }
  return "no error";
}

TEST(DistortedMeshCase, BadValuesNameTheKey) {
  EXPECT_EQ(error_key("jitter = 0.5\n"), "mesh.jitter");
  EXPECT_EQ(error_key("jitter = -0.1\n"), "mesh.jitter");
  EXPECT_EQ(error_key("flips = 1.5\n"), "mesh.flips");
  EXPECT_EQ(error_key("flips = \"many\"\n"), "mesh.flips");
  EXPECT_EQ(error_key("seed = -1\n"), "mesh.seed");
  EXPECT_EQ(error_key("seed = 1.5\n"), "mesh.seed");
  EXPECT_EQ(error_key("jitter = 0.3\nflips = 0.5\nseed = 7\n"), "no error");
}

// cases/demo.toml with its [mesh] section replaced by a mesh file of meshes/ (fit = control:
// on a flat disk the limit surface is then flat whatever the triangles; the demo's
// fit = interpolate folds on an irregular mesh, docs/stability.md, "Stiff and extreme cases").
RunResult run_demo_on(const std::string& mesh_file, const std::string& name) {
  const auto demo = std::filesystem::path(MEMSHELL_SOURCE_DIR) / "cases" / "demo.toml";
  std::ifstream in(demo);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const auto begin = text.find("[mesh]");
  const auto end = text.find("\n[", begin);
  EXPECT_NE(begin, std::string::npos);
  text.replace(begin, end - begin,
               "[mesh]\nfile = \"../meshes/" + mesh_file + "\"\nfit = \"control\"\n");
  // A mesh file's rim is loop 0 (the name "outer" is the generator's). No stability analysis
  // and no mesh files: the tests read the Newton iterations and the measures.
  const LoadedCase lc = load_case_from_string(
      text, demo.string(),
      {"boundary.0.loop=0", "measure.1.loop=0", "solver.stability=false", "output.formats=[]",
       "output.refine=0"});
  RunSettings settings;
  settings.out_dir = test::fresh_dir("distorted", name);
  settings.threads = 1;
  return run_case(lc, settings, Log());
}

// tools/stress rows mesh_hex and mesh_v3_v12 (measured: 17 and 56 Newton iterations in all,
// w/R 0.1051 and 0.1140, +8 %, about the spread between the undistorted generated and hex
// disks at this h = 20 nm). A valence-12 vertex next to a valence-3 one under the point force,
// a 168-degree cap and 0.9-degree needles must not stop the solve, and must not move the tip
// by more than the discretisation error does.
TEST(DistortedMeshCase, ValenceTwelveNextToThreeStillConverges) {
  const RunResult hex = run_demo_on("stress_disk_hex.obj", "hex");
  const RunResult bad = run_demo_on("stress_disk_v3_v12.obj", "v3_v12");
  ASSERT_TRUE(hex.converged);
  ASSERT_TRUE(bad.converged);
  ASSERT_EQ(bad.summary.steps.size(), 6u);
  int iterations = 0;
  for (const auto& s : bad.summary.steps) iterations += s.newton_iterations;
  EXPECT_LE(iterations, 80);
  const double w_hex = test::measure(hex.summary.steps.back(), "tip");
  const double w_bad = test::measure(bad.summary.steps.back(), "tip");
  EXPECT_GT(w_hex, 0.09 * 80.0);  // the demo's tip, w/R ~ 0.1 (not a trivial solve)
  EXPECT_NEAR(w_bad / w_hex, 1.0, 0.12);
}

}  // namespace
}  // namespace memshell::scene
