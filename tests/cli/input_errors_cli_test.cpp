// Wrong input through the executable (MEMSHELL_EXE): each case must give exit 2 (or run)
// with a message that names the flag, key (with its line) or element, never a library's
// raw message, a silently wrong number or a default taken in place of what was asked.
#include <gtest/gtest.h>

#include "cli_fixture.h"
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/solver/linear_backend.h"

namespace {

namespace fs = std::filesystem;

using Result = memshell::test::CliResult;

class InputErrors : public memshell::test::CliTest {
 protected:
  InputErrors() : CliTest("memshell_input_errors_", true) {}
  static std::string demo() { return q(std::string(MEMSHELL_SOURCE_DIR) + "/cases/demo.toml"); }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(InputErrors, ATensionBeyondWhatTheHessianResolvesNamesTheKeyAndLine) {
  // 1e300 pN/nm used to reach the eigen solver and end with exit 1 "TridiagEigen: eigen
  // decomposition failed".
  const Result r = run("run " + demo() + " --out o --quiet --set constraints.tension=1e300");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "constraints.tension")) << r.err;
  EXPECT_FALSE(contains(r.err, "TridiagEigen")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
}

// The mesh gauge where it is not wired (local area, arc length, open patches): refused naming the key,
// nothing written, instead of a solve with the rows half applied.
TEST_F(InputErrors, TheMeshGaugeIsRefusedWithLocalAreaArcLengthAndOnOpenPatches) {
  const std::string src = std::string(MEMSHELL_SOURCE_DIR) + "/cases/";
  for (const std::string c : {"budding_area.toml", "vesicle_pear_arc.toml", "tube_pulling.toml"}) {
    const Result r = run("run " + q(src + c) + " --out o --quiet --set 'solver.update=\"gauge\"'");
    EXPECT_EQ(r.code, 2) << c << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "solver.update")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json")) << c;
  }
}

// A mesh that passes through itself (an icosphere with one vertex pushed through the far
// side) is refused before any work, naming the key, the mesh and the first face pair;
// --allow-self-intersections runs it with the same sentence as a warning.
TEST_F(InputErrors, ASelfIntersectingMeshIsRefusedNamingTheFacePairUnlessAllowed) {
  memshell::mesh::TriangleMesh pushed = memshell::mesh::icosphere(10.0, 2);
  pushed.positions[memshell::mesh::VertexId(7)] *= -1.5;
  memshell::mesh::io::write_mesh(file("pushed.obj"), pushed);
  const std::string c = write("pushed.toml",
                              "[case]\nname = \"pushed\"\n[mesh]\nfile = \"pushed.obj\"\n"
                              "[material]\nkB = 20.0\n[constraints]\narea = \"global\"\n"
                              "[solver]\nmax_iterations = 2\nstability = false\n"
                              "[output]\nformats = []\n");
  const Result r = run("run " + q(c) + " --out o");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "mesh.file")) << r.err;
  EXPECT_TRUE(contains(r.err, "pushed.obj intersects itself: faces ")) << r.err;
  EXPECT_TRUE(contains(r.err, "--allow-self-intersections")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o")) << r.err;

  const Result allowed = run("run " + q(c) + " --out o --allow-self-intersections");
  EXPECT_NE(allowed.code, 2) << allowed.err;  // 0 or 3: it is solved
  EXPECT_TRUE(contains(allowed.err, "warning")) << allowed.err;
  EXPECT_TRUE(contains(allowed.err, "intersects itself: faces ")) << allowed.err;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "summary.json") ||
              fs::exists(dir_ / "o.failed-1" / "summary.json"))
      << allowed.err;
}

// --backend: an unknown name, and petsc in a build without it, are exit 2 naming the flag
// with nothing written; the serial backend is refused with the axisymmetric solver's peer.
TEST_F(InputErrors, TheBackendFlagIsCheckedAndPetscNeedsABuildWithIt) {
  const Result bogus = run("run " + demo() + " --out o --quiet --backend cuda");
  EXPECT_EQ(bogus.code, 2) << bogus.err;
  EXPECT_TRUE(contains(bogus.err, "--backend")) << bogus.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  const Result petsc = run("run " + demo() + " --out o --quiet --backend petsc --axisymmetric");
  EXPECT_EQ(petsc.code, 2) << petsc.err;
  EXPECT_TRUE(contains(petsc.err, "--backend")) << petsc.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  if (!memshell::solver::petsc_available()) {
    const Result r = run("run " + demo() + " --out o --quiet --backend petsc");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "--backend")) << r.err;
    EXPECT_TRUE(contains(r.err, "MEMSHELL_PETSC")) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "o"));
  }
}

TEST_F(InputErrors, EnergyFlagsAreCheckedLikeTheCaseFileKeys) {
  for (const std::string flags : {"--kB nan", "--kB -1", "--kG inf", "--H0 nan", "--kB=-0.5"}) {
    const Result r = run("energy icosphere:R=1,level=1 --json " + flags);
    EXPECT_EQ(r.code, 2) << flags << ": " << r.out << r.err;
    const std::string flag = flags.substr(0, flags.find_first_of(" ="));
    EXPECT_TRUE(contains(r.err, flag)) << flags << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << flags;
  }
  const Result ok = run("energy icosphere:R=1,level=1 --json --kB 0");
  EXPECT_EQ(ok.code, 0) << ok.err;
}

TEST_F(InputErrors, AnObjCoordinateWithoutExponentIsReadRightOrRefusedNamingTheLine) {
  // 1.2e29 written out in full: assimp's parser overflows its integer part and gives 0.
  const std::string full = "120000000000000000000000000000.0";
  const std::string bad = write("big.obj", "v 0 0 0\nv " + full + " 0 0\nv 0 " + full +
                                               " 0\nv 0 0 " + full + "\nf 2 3 4\nf 1 3 2\n"
                                               "f 1 4 3\nf 1 2 4\n");
  const Result r = run("mesh info " + q(bad));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_TRUE(contains(r.err, "big.obj")) << r.err;
  EXPECT_TRUE(contains(r.err, "line 2")) << r.err;
  EXPECT_TRUE(contains(r.err, "vertex 1")) << r.err;
  // With an exponent the same tetrahedron is read at its size.
  const std::string good = write("big_e.obj", "v 0 0 0\nv 1.2e29 0 0\nv 0 1.2e29 0\nv 0 0 1.2e29\n"
                                              "f 2 3 4\nf 1 3 2\nf 1 4 3\nf 1 2 4\n");
  const Result g = run("mesh info --json " + q(good));
  ASSERT_EQ(g.code, 0) << g.err;
  const auto j = nlohmann::json::parse(g.out);
  EXPECT_NEAR(j["bbox"]["max"][0].get<double>() / 1.2e29, 1.0, 1e-6);
}

TEST_F(InputErrors, ADirectoryGivenAsMeshIsNamedAsADirectory) {
  fs::create_directories(dir_ / "scan.obj");
  for (const std::string cmd : {"mesh info scan.obj", "mesh convert scan.obj -o x.ply",
                                 "mesh repair scan.obj -o x.obj", "energy scan.obj"}) {
    const Result r = run(cmd);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_TRUE(contains(r.err, "scan.obj")) << cmd << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "directory")) << cmd << ": " << r.err;
  }
  // The same directory as a case file's mesh.file: the case file, the key and its line.
  write("case.toml", "[case]\nname = \"d\"\n[mesh]\nfile = \"scan.obj\"\n[material]\nkB = 40.0\n");
  const Result r = run("run case.toml --out o --quiet");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "case.toml:4")) << r.err;
  EXPECT_TRUE(contains(r.err, "mesh.file")) << r.err;
  EXPECT_TRUE(contains(r.err, "scan.obj' is a directory")) << r.err;
  EXPECT_FALSE(contains(r.err, "not found")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(InputErrors, ABinaryStlWithALyingTriangleCountNamesTheCountAndTheSize) {
  std::string data(80, '\0');
  const std::uint32_t declared = 1000;
  for (int b = 0; b < 4; ++b) data += static_cast<char>((declared >> (8 * b)) & 0xff);
  data += std::string(2 * 50, '\0');  // two triangles' worth of bytes
  const std::string stl = write("lying.stl", data);
  const Result r = run("mesh info " + q(stl));
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "lying.stl")) << r.err;
  EXPECT_TRUE(contains(r.err, "1000 triangles")) << r.err;
  EXPECT_TRUE(contains(r.err, "184 bytes")) << r.err;
  EXPECT_FALSE(contains(r.err, "storage representation")) << r.err;
}

TEST_F(InputErrors, RemeshZeroGetsAShortMessageNamingTheFlag) {
  for (const std::string h : {"0", "-1", "nan", "abc"}) {
    const Result r = run("mesh repair icosphere:R=1,level=1 -o x.obj --remesh " + h);
    EXPECT_EQ(r.code, 2) << h;
    EXPECT_TRUE(contains(r.err, "--remesh")) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;  // no printed double range
    EXPECT_FALSE(fs::exists(dir_ / "x.obj"));
  }
}

TEST_F(InputErrors, ConvertAndRepairTakeGeneratorSpecs) {
  const Result c = run("mesh convert icosphere:R=2,level=2 -o ico.ply");
  ASSERT_EQ(c.code, 0) << c.err;
  const Result r = run("mesh repair torus:R=2,r=1,n=16,m=8 -o torus.obj");
  ASSERT_EQ(r.code, 0) << r.err;
  const Result info = run("mesh info --json torus.obj");
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["faces"], 2 * 16 * 8);
  EXPECT_EQ(j["genus"], 1);
  const Result ico = run("mesh info --json ico.ply");
  ASSERT_EQ(ico.code, 0) << ico.err;
  EXPECT_EQ(nlohmann::json::parse(ico.out)["vertices"], 162);
  // A word that is neither a file nor a spec.
  const Result none = run("mesh convert nosuch -o x.obj");
  EXPECT_EQ(none.code, 2);
  EXPECT_TRUE(contains(none.err, "nosuch")) << none.err;
}

TEST_F(InputErrors, AnEmptyOutputDirectoryIsRefused) {
  const Result r = run("run " + demo() + " --out '' --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "--out")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  const Result s = run("study convergence " + demo() + " --levels 0:0 --out ''");
  EXPECT_EQ(s.code, 2);
  EXPECT_TRUE(contains(s.err, "--out")) << s.err;
}

TEST_F(InputErrors, APressureLoadOnAnOpenDiskNamesTheLoadAndItsLine) {
  const std::string c = write("p.toml", R"([case]
name = "p"
[mesh]
generator = "disk"
radius = 10.0
edge_length = 2.5
[material]
kB = 40.0
[[boundary]]
loop = "outer"
condition = "clamped"

[[load]]
type = "pressure"
value = 0.01
)");
  const Result r = run("run " + q(c) + " --out o --quiet");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(contains(r.err, "p.toml:14: load[0].type")) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

TEST_F(InputErrors, ThreadsAndMemoryFlagsNameThemselves) {
  const Result t = run("run " + demo() + " --out o --quiet --threads -2");
  EXPECT_EQ(t.code, 2);
  EXPECT_TRUE(contains(t.err, "--threads")) << t.err;
  const Result m = run("run " + demo() + " --out o --quiet --max-memory 12X");
  EXPECT_EQ(m.code, 2);
  EXPECT_TRUE(contains(m.err, "--max-memory")) << m.err;
}

TEST_F(InputErrors, RunsBeyondTheMemoryBudgetAreRefusedNamingTheKeyAndTheEstimate) {
  const std::string sphere = q(std::string(MEMSHELL_SOURCE_DIR) + "/cases/sphere_relax.toml");
  struct Row {
    std::string args, key;
  };
  for (const Row& r : {Row{demo() + " --set mesh.edge_length=0.5", "mesh.edge_length"},
                       Row{sphere + " --set mesh.level=8", "mesh.level"},
                       Row{sphere + " --set mesh.refine=6", "mesh.refine"},
                       Row{demo() + " --set continuation.steps=1000000", "continuation.steps"}}) {
    const Result res = run("run " + r.args + " --out o --quiet --max-memory 2G");
    EXPECT_EQ(res.code, 2) << r.args << ": " << res.err;
    EXPECT_TRUE(contains(res.err, r.key + ": ")) << res.err;
    EXPECT_TRUE(contains(res.err, "predicted peak memory")) << res.err;
    EXPECT_TRUE(contains(res.err, "control points")) << res.err;
    EXPECT_FALSE(fs::exists(dir_ / "o" / "summary.json"));
  }
  // An imported mesh is estimated from its size once read.
  ASSERT_EQ(run("mesh convert icosphere:R=10,level=5 -o ball.ply").code, 0);
  write("ball.toml", "[case]\nname = \"ball\"\n[mesh]\nfile = \"ball.ply\"\n[material]\nkB = 20.0\n");
  const Result file = run("run ball.toml --out o --quiet --max-memory 100M");
  EXPECT_EQ(file.code, 2) << file.err;
  EXPECT_TRUE(contains(file.err, "ball.toml:4: mesh.file: ")) << file.err;
  // Remeshing to a tiny edge length: faces from the area over the edge length squared.
  const Result remesh = run("mesh repair icosphere:R=1,level=2 -o x.obj --remesh 1e-6");
  EXPECT_EQ(remesh.code, 2);
  EXPECT_TRUE(contains(remesh.err, "--remesh: ")) << remesh.err;
  EXPECT_TRUE(contains(remesh.err, "faces, predicted peak memory")) << remesh.err;
  EXPECT_FALSE(fs::exists(dir_ / "x.obj"));
  // A generator spec is refused before it is built.
  const Result spec = run("energy icosphere:R=1,level=8 --max-memory 64M");
  EXPECT_EQ(spec.code, 2);
  EXPECT_TRUE(contains(spec.err, "level: ")) << spec.err;
}

}  // namespace
