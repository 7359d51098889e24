// Round trips through every format, STL soup welding, OBJ groups, OFF reading.
#include <gtest/gtest.h>

#include "io_test_util.h"
#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/io/write_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"

namespace memshell::mesh::io {
namespace {

using test::TempDir;

Topology topology_of(const TriangleMesh& m) {
  const Connectivity c(m);
  return compute_topology(m, c);
}

struct Format {
  std::string ext;
  MeshEncoding encoding;
};

class RoundTrip : public ::testing::TestWithParam<Format> {};

TEST_P(RoundTrip, SphereKeepsVerticesFacesAndOrientation) {
  const TempDir dir;
  const TriangleMesh sphere = icosphere(2.0, 2);  // 162 vertices, 320 faces
  const std::string path = dir.file("sphere" + GetParam().ext);
  write_mesh(path, sphere, GetParam().encoding);
  const ImportResult in = import_mesh(path, Log());
  EXPECT_EQ(in.mesh.vertex_count(), 162u);
  EXPECT_EQ(in.mesh.face_count(), 320u);
  EXPECT_TRUE(in.report.problems.empty()) << in.report.problems.front().message;
  // Same triangles, same orientation (positions written in single precision by assimp).
  EXPECT_EQ(test::face_positions(in.mesh, 1e4), test::face_positions(sphere, 1e4));
  const Topology t = topology_of(in.mesh);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_GT(*compute_quality(in.mesh, true).volume, 0.0);
}

TEST_P(RoundTrip, AnnulusKeepsBothRims) {
  const TempDir dir;
  const TriangleMesh ring = annulus(1.0, 2.0, 0.25);
  const std::string path = dir.file("ring" + GetParam().ext);
  write_mesh(path, ring, GetParam().encoding);
  const TriangleMesh in = read_mesh(path);
  EXPECT_EQ(in.vertex_count(), ring.vertex_count());
  EXPECT_EQ(in.face_count(), ring.face_count());
  EXPECT_EQ(test::face_positions(in, 1e4), test::face_positions(ring, 1e4));
  EXPECT_EQ(topology_of(in).boundary_loops.size(), 2u);
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(Format{".obj", MeshEncoding::ascii},
                                           Format{".ply", MeshEncoding::ascii},
                                           Format{".ply", MeshEncoding::binary},
                                           Format{".stl", MeshEncoding::ascii},
                                           Format{".stl", MeshEncoding::binary}),
                         [](const auto& info) {
                           return info.param.ext.substr(1) +
                                  (info.param.encoding == MeshEncoding::binary ? "_binary" : "_ascii");
                         });

TEST(ReadMesh, StlSoupIsWeldedIntoClosedGenusZeroMesh) {
  const TempDir dir;
  const TriangleMesh sphere = icosphere(1.0, 1);  // 42 vertices, 80 faces
  const std::string path = dir.write("soup.stl", test::ascii_stl(sphere));
  const ImportResult in = import_mesh(path, Log());
  EXPECT_EQ(in.welded_points, 3 * 80u - 42u);
  EXPECT_EQ(in.mesh.vertex_count(), 42u);
  EXPECT_EQ(in.mesh.face_count(), 80u);
  const Topology t = topology_of(in.mesh);
  EXPECT_TRUE(t.closed);
  EXPECT_EQ(t.genus, 0);
  EXPECT_EQ(t.components, 1);
}

TEST(ReadMesh, TorusFromObjHasGenusOne) {
  const TempDir dir;
  const std::string path = dir.write("torus.obj", test::obj_text(torus(3.0, 1.0, 24, 12)));
  const TriangleMesh in = read_mesh(path);
  EXPECT_EQ(in.vertex_count(), 24u * 12u);
  const Topology t = topology_of(in);
  EXPECT_EQ(t.genus, 1);
  EXPECT_EQ(t.euler_characteristic, 0);
}

TEST(ReadMesh, InwardSphereIsFlippedOutwardWithWarning) {
  TriangleMesh sphere = icosphere(1.0, 1);
  for (Face& f : sphere.faces) std::swap(f[1], f[2]);
  const TempDir dir;
  const std::string path = dir.write("inward.obj", test::obj_text(sphere));
  std::vector<std::string> warnings;
  const Log log([&](LogLevel l, const std::string& m) {
    if (l == LogLevel::warning) warnings.push_back(m);
  });
  const ImportResult in = import_mesh(path, log);
  ASSERT_EQ(in.report.problems.size(), 1u);
  EXPECT_EQ(in.report.problems[0].kind, "inward_orientation");
  EXPECT_EQ(in.report.problems[0].action, ProblemAction::repaired);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind(path + ": face 0: ", 0), 0u) << warnings[0];
  EXPECT_NEAR(*compute_quality(in.mesh, true).volume, *compute_quality(icosphere(1.0, 1), true).volume,
              1e-6);  // assimp reads OBJ in single precision
}

TEST(ReadMesh, ObjGroupsBecomeFaceGroupsAndSurviveRoundTrip) {
  const TempDir dir;
  const std::string path = dir.write("groups.obj",
                                     "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                     "g bottom\nf 1 3 2\n"
                                     "g sides\nf 1 2 4\nf 2 3 4\nf 3 1 4\n");
  const TriangleMesh in = read_mesh(path);
  ASSERT_EQ(in.group_names.size(), 2u);
  ASSERT_EQ(in.face_group.size(), 4u);
  EXPECT_EQ(in.group_names[in.face_group.raw()[0]], "bottom");
  for (int f = 1; f < 4; ++f) EXPECT_EQ(in.group_names[in.face_group.raw()[f]], "sides");
  EXPECT_EQ(in.vertex_count(), 4u);
  const std::string out = dir.file("groups_out.obj");
  write_mesh(out, in);
  const TriangleMesh back = read_mesh(out);
  EXPECT_EQ(back.vertex_count(), 4u);
  EXPECT_EQ(back.face_count(), 4u);
  ASSERT_EQ(back.group_names.size(), 2u);
  std::map<std::string, int> count;
  for (int g : back.face_group) ++count[back.group_names[g]];
  EXPECT_EQ(count["bottom"], 1);
  EXPECT_EQ(count["sides"], 3);
}

TEST(ReadMesh, OffWithQuadsIsTriangulatedAndOriented) {
  // Unit cube, six quads, outward (counter-clockwise seen from outside).
  const TempDir dir;
  const std::string path = dir.write("cube.off",
                                     "OFF\n# a comment\n8 6 0\n"
                                     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n");
  const ImportResult in = import_mesh(path, Log());
  EXPECT_EQ(in.mesh.vertex_count(), 8u);
  EXPECT_EQ(in.mesh.face_count(), 12u);
  ASSERT_EQ(in.report.problems.size(), 1u);
  EXPECT_EQ(in.report.problems[0].kind, "polygon_triangulated");
  EXPECT_EQ(in.report.problems[0].count, 6u);
  EXPECT_NEAR(*compute_quality(in.mesh, true).volume, 1.0, 1e-12);
  EXPECT_EQ(topology_of(in.mesh).genus, 0);
}

TEST(ReadMesh, PlyIsolatedVertexIsRemovedWithWarning) {
  const TempDir dir;
  const std::string path = dir.write("iso.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 4\n"
                                     "property float x\nproperty float y\nproperty float z\n"
                                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                     "0 0 0\n1 0 0\n5 5 5\n0 1 0\n3 0 1 3\n");
  const ImportResult in = import_mesh(path, Log());
  EXPECT_EQ(in.mesh.vertex_count(), 3u);
  ASSERT_EQ(in.report.problems.size(), 1u);
  EXPECT_EQ(in.report.problems[0].kind, "isolated_vertex");
  EXPECT_EQ(in.report.problems[0].first_element(), "vertex 2");
}

TEST(WriteMesh, UnknownExtensionIsInputErrorNamingFile) {
  const TempDir dir;
  try {
    write_mesh(dir.file("out.xyz"), icosphere(1.0, 0));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir.file("out.xyz"));
    EXPECT_NE(std::string(e.what()).find("unknown output mesh format '.xyz'"), std::string::npos);
  }
}

}  // namespace
}  // namespace memshell::mesh::io

namespace memshell::mesh::io::test {

TEST(WriteMesh, ObjWritesEachVertexOnceAndFacesByIndex) {
  // A repaired or converted mesh re-read must not have to weld its own corners back.
  const TempDir dir;
  const TriangleMesh m = annulus(0.5, 1.0, 0.1);
  const std::string path = dir.file("a.obj");
  write_mesh(path, m);
  std::ifstream in(path);
  std::size_t v = 0, f = 0;
  for (std::string line; std::getline(in, line);) {
    v += line.rfind("v ", 0) == 0 ? 1 : 0;
    f += line.rfind("f ", 0) == 0 ? 1 : 0;
  }
  EXPECT_EQ(v, m.vertex_count());
  EXPECT_EQ(f, m.face_count());
  const ImportResult back = import_mesh(path, Log());
  EXPECT_EQ(back.mesh.vertex_count(), m.vertex_count());
  EXPECT_EQ(back.mesh.face_count(), m.face_count());
  EXPECT_TRUE(back.report.problems.empty());
}

}  // namespace memshell::mesh::io::test
