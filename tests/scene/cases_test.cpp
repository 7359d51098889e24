// The example cases in cases/ all validate (with their meshes), and `memshell run`
// behaves as docs/design.md says: exit 2 with file:line for a bad case, a summary.json whose
// status agrees with the exit code otherwise.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/validate_case_mesh.h"

namespace memshell::scene {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> example_cases() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(MEMSHELL_SOURCE_DIR) / "cases"))
    if (e.path().extension() == ".toml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ExampleCases, AllValidate) {
  const auto cases = example_cases();
  EXPECT_GE(cases.size(), 3u);
  for (const auto& p : cases) {
    SCOPED_TRACE(p.string());
    const LoadedCase lc = load_case(p.string());
    const auto m = build_case_mesh(lc.model, Log());
    const mesh::Connectivity conn(m);
    EXPECT_NO_THROW(validate_case_mesh(lc.model, m, conn.boundary_loops()));
    EXPECT_FALSE(lc.model.description.empty()) << "give the case a description";
    for (std::size_t i = 0; i < lc.model.continuation.values.size(); ++i)
      EXPECT_NO_THROW(case_at_step(lc, i));
  }
}

TEST(ExampleCases, NamedCasesExist) {
  for (const char* name : {"sphere_relax", "vesicle_reduced_volume", "patch_point_force"})
    EXPECT_TRUE(fs::exists(fs::path(MEMSHELL_SOURCE_DIR) / "cases" / (std::string(name) + ".toml")))
        << name;
}

TEST(ImportedMesh, PathRelativeToCaseFileAndLoopsByIndex) {
  // A case as a user writes it for a reconstruction: the mesh file next to the cases.
  const std::string file = (fs::path(MEMSHELL_SOURCE_DIR) / "cases" / "imported.toml").string();
  const std::string text =
      "[mesh]\nfile = \"../meshes/disk.obj\"\n[material]\nkB = 40.0\n"
      "[constraints]\ntension = 0.01\n[[boundary]]\nloop = 0\ncondition = \"clamped\"\n"
      "[[load]]\ntype = \"point_force\"\npoint = [0, 0, 0]\nvalue = 1.0\n";
  const LoadedCase lc = load_case_from_string(text, file);
  EXPECT_EQ(fs::path(lc.model.mesh.resolved_file),
            (fs::path(MEMSHELL_SOURCE_DIR) / "meshes" / "disk.obj").lexically_normal());
  const auto m = build_case_mesh(lc.model, Log());
  const mesh::Connectivity conn(m);
  ASSERT_EQ(conn.boundary_loops().size(), 1u);
  EXPECT_TRUE(validate_case_mesh(lc.model, m, conn.boundary_loops()).empty());
  // Imported meshes have no named rims: the message says to use an index.
  std::string named = text;
  named.replace(named.find("loop = 0"), 8, "loop = \"outer\"");
  const LoadedCase lc2 = load_case_from_string(named, file);
  try {
    validate_case_mesh(lc2.model, m, conn.boundary_loops());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "boundary[0].loop");
    EXPECT_EQ(e.line(), 8);
    EXPECT_NE(std::string(e.what()).find("use an index"), std::string::npos) << e.what();
  }
}

struct RunOutput {
  int code;
  std::string err;
};

RunOutput run(const std::string& args, const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(MEMSHELL_EXE) + " " + args + " 2> " + err.string() + " > " +
                          (dir / "stdout.txt").string();
  const int status = std::system(cmd.c_str());
  std::ifstream in(err);
  std::ostringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("memshell_scene_test_" + name);
  fs::remove_all(d);
  return d;
}

TEST(RunCommand, BadCaseExitsTwoWithFileLineAndKey) {
  const fs::path d = scratch("bad");
  fs::create_directories(d);
  std::ofstream(d / "bad.toml") << "[mesh]\ngenerator = \"icosphere\"\nradius = 1.0\nlevel = 1\n"
                                   "[material]\nkB = -2.0\n";
  const RunOutput r2 =
      run("run " + (d / "bad.toml").string() + " --out " + (d / "out").string(), d);
  EXPECT_EQ(r2.code, 2) << r2.err;
  EXPECT_NE(r2.err.find("bad.toml:6: material.kB: must be >= 0"), std::string::npos) << r2.err;
  EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}

TEST(RunCommand, UnknownSetPathExitsTwo) {
  const fs::path d = scratch("set");
  const std::string c = (fs::path(MEMSHELL_SOURCE_DIR) / "cases" / "sphere_relax.toml").string();
  const RunOutput r =
      run("run " + c + " --out " + (d / "out").string() + " --set solver.tolerence=1e-9", d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("solver.tolerence"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("did you mean 'tolerance'"), std::string::npos) << r.err;
}

TEST(RunCommand, SummaryAgreesWithExitCodeAndRecordsOverrides) {
  const fs::path d = scratch("run");
  const std::string c = (fs::path(MEMSHELL_SOURCE_DIR) / "cases" / "sphere_relax.toml").string();
  const RunOutput r = run("run " + c + " --out " + (d / "out").string() +
                              " --quiet --set solver.max_iterations=7 --set mesh.level=1",
                          d);
  ASSERT_TRUE(r.code == 0 || r.code == 1 || r.code == 3) << r.err;
  std::ifstream in(d / "out" / "summary.json");
  ASSERT_TRUE(in) << r.err;
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("status"), r.code == 0 ? "converged" : "failed");
  EXPECT_EQ(j.at("case"), "sphere_relax");
  EXPECT_EQ(j.at("overrides").at("solver.max_iterations"), "7");
  EXPECT_EQ(j.at("overrides").at("mesh.level"), "1");
  EXPECT_EQ(j.at("mesh").at("vertices"), 42);  // icosphere level 1
  EXPECT_EQ(j.at("mesh").at("genus"), 0);
  EXPECT_EQ(j.at("mesh").at("boundary_loops"), 0);
  if (r.code != 0) {
    EXPECT_FALSE(j.at("reason").get<std::string>().empty());
  }
  EXPECT_TRUE(fs::exists(d / "out" / "history.csv"));
}

}  // namespace
}  // namespace memshell::scene
