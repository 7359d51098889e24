// End-to-end tests of `memshell mesh info|repair|convert`: the binary at MEMSHELL_EXE is
// run on files in a temporary directory; exit codes (0, 2), stderr messages naming the
// file and element, and the JSON fields of docs/design.md are checked.
#include <gtest/gtest.h>

#include "cli_fixture.h"
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/write_mesh.h"

namespace memshell::cli {
namespace {

namespace fs = std::filesystem;

using Result = test::CliResult;

class MeshCli : public test::CliTest {
 protected:
  MeshCli() : CliTest("memshell_cli_", false) {}
};

TEST_F(MeshCli, EnergyOnARandomDelaunaySphereUsesTheNormalFitAndWarnsForInterpolate) {
  // docs/convergence.md: on random Delaunay meshes the exact interpolation folds the control
  // net (int H^2 dA error 1.6 .. 550), the default normal fit stays within 8 %.
  const std::string spec = "random_sphere:R=1,n=1000,separation=0.5";
  const Result d = run("energy " + spec + " --json");
  ASSERT_EQ(d.code, 0) << d.err;
  const auto j = nlohmann::json::parse(d.out);
  EXPECT_EQ(j["fit"], "normal");
  const double four_pi = 4.0 * std::acos(-1.0);
  EXPECT_LT(std::abs(j["willmore"].get<double>() - four_pi) / four_pi, 0.08);
  EXPECT_LT(std::abs(j["area"].get<double>() - four_pi) / four_pi, 2e-3);
  EXPECT_EQ(d.err.find("warning"), std::string::npos) << d.err;
  const Result i = run("energy " + spec + " --fit interpolate --json");
  ASSERT_EQ(i.code, 0) << i.err;
  EXPECT_NE(i.err.find("interpolate fit moved control points"), std::string::npos) << i.err;
  EXPECT_GT(std::abs(nlohmann::json::parse(i.out)["willmore"].get<double>() - four_pi) / four_pi, 1.0);
  EXPECT_EQ(run("energy " + spec + " --fit nonsense").code, 2);
}

TEST_F(MeshCli, InfoJsonOnTorusSaysGenusOne) {
  const std::string path = file("torus.obj");
  mesh::io::write_mesh(path, mesh::torus(3.0, 1.0, 24, 12));
  const Result r = run("mesh info " + q(path) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"vertices", "faces", "edges", "boundary_loops", "components", "genus",
                          "euler_characteristic", "closed", "oriented", "valence_histogram",
                          "min_angle_deg", "max_aspect_ratio", "bbox", "area", "volume", "problems"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["vertices"], 288);
  EXPECT_EQ(j["faces"], 576);
  EXPECT_EQ(j["edges"], 864);
  EXPECT_EQ(j["genus"], 1);
  EXPECT_EQ(j["euler_characteristic"], 0);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["oriented"], true);
  EXPECT_EQ(j["boundary_loops"].size(), 0u);
  EXPECT_EQ(j["valence_histogram"]["6"], 288);
  EXPECT_TRUE(j["problems"].empty());
  // Polyhedral torus volume is a little below 2 pi^2 R r^2 = 59.2 nm^3.
  EXPECT_GT(j["volume"].get<double>(), 55.0);
  EXPECT_LT(j["volume"].get<double>(), 2 * M_PI * M_PI * 3.0);
}

TEST_F(MeshCli, InfoReportsSelfIntersectionsWithFacePairAndPosition) {
  mesh::TriangleMesh pushed = mesh::icosphere(1.0, 2);
  pushed.positions[mesh::VertexId(7)] *= -1.5;  // through the far side of the sphere
  const std::string path = file("pushed.obj");
  mesh::io::write_mesh(path, pushed);
  const Result r = run("mesh info " + q(path) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& si = j["self_intersections"];
  ASSERT_GT(si["count"].get<int>(), 0) << si;
  ASSERT_FALSE(si["pairs"].empty());
  const auto& first = si["pairs"][0];
  ASSERT_EQ(first["faces"].size(), 2u);
  EXPECT_LT(first["faces"][0].get<int>(), first["faces"][1].get<int>());
  ASSERT_EQ(first["position"].size(), 3u);
  // The intersections lie inside the unit sphere's hull (the pushed vertex is at 1.5).
  EXPECT_LT(std::hypot(first["position"][0].get<double>(), first["position"][1].get<double>(),
                       first["position"][2].get<double>()),
            1.5);
  bool listed = false;
  for (const auto& p : j["problems"])
    if (p["kind"] == "self_intersection") {
      listed = true;
      EXPECT_EQ(p["element_type"], "face_pair");
      EXPECT_EQ(p["count"], si["count"]);
      EXPECT_EQ(p["elements"][0], first["faces"]);
    }
  EXPECT_TRUE(listed) << j["problems"];

  const Result text = run("mesh info " + q(path));
  ASSERT_EQ(text.code, 0) << text.err;
  const std::string expected = "self-intersections: " + std::to_string(si["count"].get<int>()) +
                               " (first: faces " + std::to_string(first["faces"][0].get<int>()) +
                               " and " + std::to_string(first["faces"][1].get<int>()) + " at (";
  EXPECT_NE(text.out.find(expected), std::string::npos) << text.out;

  const Result clean = run("mesh info 'icosphere:R=1,level=2' --json");
  ASSERT_EQ(clean.code, 0) << clean.err;
  const auto jc = nlohmann::json::parse(clean.out);
  EXPECT_EQ(jc["self_intersections"]["count"], 0);
  EXPECT_TRUE(jc["self_intersections"]["pairs"].empty());
  EXPECT_TRUE(jc["problems"].empty());
}

TEST_F(MeshCli, InfoJsonOnAnnulusListsTwoBoundaryLoops) {
  const std::string path = file("annulus.ply");
  const mesh::TriangleMesh ring = mesh::annulus(1.0, 2.0, 0.25);
  mesh::io::write_mesh(path, ring, mesh::io::MeshEncoding::binary);
  const Result r = run("mesh info " + q(path) + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["boundary_loops"].size(), 2u);
  // Inner rim (r = 1) and outer rim (r = 2) at spacing ~0.25: about 25 and 50 vertices.
  for (const auto& loop : j["boundary_loops"]) EXPECT_GT(loop["vertices"].get<int>(), 15);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_EQ(j["euler_characteristic"], 0);
  EXPECT_EQ(j["closed"], false);
  EXPECT_FALSE(j.contains("volume"));
  EXPECT_EQ(j["vertices"], ring.vertex_count());
  EXPECT_NEAR(j["area"].get<double>(), 3 * M_PI, 0.1);
}

TEST_F(MeshCli, InfoOnGeneratorSpecReportsLoopFacts) {
  // Level 2: the 12 valence-5 vertices are isolated, no global subdivision.
  Result r = run("mesh info 'icosphere:R=1,level=2' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["vertices"], 162);
  EXPECT_EQ(j["loop_subdivision"]["extraordinary_vertices"], 12);
  EXPECT_EQ(j["loop_subdivision"]["multi_extraordinary_faces"], 0);
  EXPECT_EQ(j["loop_subdivision"]["global_subdivision"], false);
  EXPECT_EQ(j["loop_subdivision"]["control_points"], 162);
  // The icosahedron: every face has three extraordinary vertices, one global subdivision
  // (12 + 30 control points).
  r = run("mesh info 'icosphere:R=1,level=0' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["loop_subdivision"]["multi_extraordinary_faces"], 20);
  EXPECT_EQ(j["loop_subdivision"]["global_subdivision"], true);
  EXPECT_EQ(j["loop_subdivision"]["control_points"], 42);
  // A disk: ghost control points, boundary vertices counted with control valence k + 3.
  r = run("mesh info 'disk:R=1,h=0.25' --json");
  ASSERT_EQ(r.code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["loop_subdivision"]["ghost_control_points"].get<int>(), 0);
  // A bad key is an input error naming it.
  r = run("mesh info 'disk:R=1,hh=0.2'");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'hh'"), std::string::npos) << r.err;
}

TEST_F(MeshCli, InfoTextOnStlSoupOfSphere) {
  std::ostringstream stl;
  const mesh::TriangleMesh s = mesh::icosphere(1.0, 1);
  stl.precision(17);
  stl << "solid s\n";
  for (const auto& f : s.faces) {
    stl << "facet normal 0 0 0\nouter loop\n";
    for (auto v : f) stl << "vertex " << s.positions[v].transpose() << '\n';
    stl << "endloop\nendfacet\n";
  }
  stl << "endsolid s\n";
  const std::string path = write("sphere.stl", stl.str());
  const Result r = run("mesh info " + q(path));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("vertices: 42"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("genus: 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("closed: yes"), std::string::npos) << r.out;
}

struct BadCase {
  std::string name, content, element, words;
};

TEST_F(MeshCli, BrokenMeshesExitWithTwoAndNameFileAndElement) {
  std::string truncated(80, '\0');
  const std::uint32_t n = 1000;
  truncated.append(reinterpret_cast<const char*>(&n), 4);
  truncated.append(100, '\0');
  const std::vector<BadCase> cases = {
      {"nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", "vertex 1: ", "non-finite"},
      {"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 1000000000\n", "face 0: ", "out of range"},
      {"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1000000000\n", "face 0: ", "out of range"},
      {"book.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
       "edge (0, 1): ", "shared by 3 faces"},
      {"bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n", "vertex 0: ",
       "separate fans"},
      {"sliver.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\nf 1 2 3\nf 1 3 4\nf 1 5 2\n",
       "face 2: ", "zero area"},
      {"empty.stl", "", "", "file is empty"},
      {"truncated.stl", truncated, "triangle count: ", "declares"},
      {"mesh.xyz", "hello\n", "", "unknown mesh format"},
  };
  for (const BadCase& c : cases) {
    const std::string path = write(c.name, c.content);
    const Result r = run("mesh info " + q(path) + " --json");
    EXPECT_EQ(r.code, 2) << c.name << ": " << r.err;
    const std::string prefix = "error: " + path + ": " + c.element;
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.name << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.name << ": " << r.out;
  }
  const Result missing = run("mesh info " + q(file("missing.obj")));
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(missing.err.rfind("error: " + file("missing.obj") + ": no such file", 0), 0u) << missing.err;
}

TEST_F(MeshCli, RepairRemovesDegenerateFaceAndReportsHole) {
  const std::string path =
      write("sliver.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\nf 1 2 3\nf 1 3 4\nf 1 5 2\n");
  const std::string out = file("fixed.obj");
  const Result r = run("mesh repair " + q(path) + " -o " + q(out));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + path + ": face 2: "), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("holes (boundary loops): 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("loop 0: 4 vertices"), std::string::npos) << r.out;
  const Result info = run("mesh info " + q(out) + " --json");
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["faces"], 2);
  EXPECT_EQ(j["vertices"], 4);
}

TEST_F(MeshCli, RepairWithRemeshKeepsRims) {
  const std::string path = file("annulus.obj");
  mesh::io::write_mesh(path, mesh::annulus(1.0, 2.0, 0.5));
  const std::string out = file("remeshed.stl");
  const Result r = run("mesh repair " + q(path) + " -o " + q(out) + " --remesh 0.2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("holes (boundary loops): 2"), std::string::npos) << r.out;
  const Result info = run("mesh info " + q(out) + " --json");
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["boundary_loops"].size(), 2u);
  EXPECT_EQ(j["genus"], 0);
  EXPECT_GT(j["faces"].get<int>(), 300);
  const Result bad = run("mesh repair " + q(path) + " -o " + q(out) + " --remesh -1");
  EXPECT_EQ(bad.code, 2);
}

TEST_F(MeshCli, ConvertRoundTripKeepsCounts) {
  const std::string path = file("sphere.obj");
  mesh::io::write_mesh(path, mesh::icosphere(1.0, 2));
  for (const std::string ext : {".ply", ".stl", ".obj"}) {
    const std::string out = file("converted" + ext);
    const Result r = run("mesh convert " + q(path) + " -o " + q(out));
    ASSERT_EQ(r.code, 0) << ext << ": " << r.err;
    const Result info = run("mesh info " + q(out) + " --json");
    ASSERT_EQ(info.code, 0) << ext << ": " << info.err;
    const auto j = nlohmann::json::parse(info.out);
    EXPECT_EQ(j["vertices"], 162) << ext;
    EXPECT_EQ(j["faces"], 320) << ext;
    EXPECT_EQ(j["genus"], 0) << ext;
  }
  const Result bad = run("mesh convert " + q(path) + " -o " + q(file("out.xyz")));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.err.rfind("error: " + file("out.xyz") + ": -o: unknown output mesh format", 0), 0u) << bad.err;
}

}  // namespace
}  // namespace memshell::cli
