// [mesh] edge_length_outer: a graded disk/annulus from a case file (the same mesh as the
// generator call), and bad values are InputErrors naming mesh.edge_length_outer.
#include <gtest/gtest.h>

#include "memshell/core/error.h"
#include "memshell/core/log.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"

namespace memshell::scene {
namespace {

std::string annulus_case(const std::string& extra) {
  return R"([mesh]
generator = "annulus"
inner = 11.0
outer = 60.0
edge_length = 1.5
)" + extra + R"(
[material]
kB = 30.0
)";
}

std::string error_key(const std::string& text) {
  try {
    load_case_from_string(text, "test.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.toml");
    EXPECT_NE(std::string(e.what()).find("edge_length_outer"), std::string::npos) << e.what();
    return e.key();
  }
  return "no error";
}

TEST(GradedMeshCase, EdgeLengthOuterBuildsTheGradedMesh) {
  const LoadedCase lc = load_case_from_string(annulus_case("edge_length_outer = 6.0\n"), "t.toml");
  EXPECT_DOUBLE_EQ(lc.model.mesh.edge_length_outer, 6.0);
  const mesh::TriangleMesh m = build_case_mesh(lc.model, Log());
  const mesh::TriangleMesh g = mesh::annulus(11.0, 60.0, 1.5, 6.0);
  ASSERT_EQ(m.vertex_count(), g.vertex_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_EQ(m.positions[m.vertex(i)], g.positions[g.vertex(i)]);
  // Without the key: the uniform mesh.
  const LoadedCase u = load_case_from_string(annulus_case(""), "t.toml");
  EXPECT_EQ(u.model.mesh.edge_length_outer, 0.0);
  EXPECT_EQ(build_case_mesh(u.model, Log()).vertex_count(),
            mesh::annulus(11.0, 60.0, 1.5).vertex_count());
}

TEST(GradedMeshCase, RegularRimsBuildsTheRegularRimMesh) {
  const LoadedCase lc = load_case_from_string(annulus_case("regular_rims = true\n"), "t.toml");
  EXPECT_TRUE(lc.model.mesh.regular_rims);
  const mesh::TriangleMesh m = build_case_mesh(lc.model, Log());
  const mesh::TriangleMesh g = mesh::annulus(11.0, 60.0, 1.5, 0.0, true);
  ASSERT_EQ(m.vertex_count(), g.vertex_count());
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_EQ(m.positions[m.vertex(i)], g.positions[g.vertex(i)]);
  EXPECT_FALSE(load_case_from_string(annulus_case(""), "t.toml").model.mesh.regular_rims);
  try {
    load_case_from_string(R"([mesh]
generator = "tube"
radius = 5.0
length = 20.0
edge_length = 2.0
regular_rims = true
[material]
kB = 30.0
)", "test.toml");
    ADD_FAILURE() << "regular_rims on a tube must be refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "mesh.regular_rims") << e.what();
  }
}

TEST(GradedMeshCase, BadEdgeLengthOuterNamesTheKey) {
  EXPECT_EQ(error_key(annulus_case("edge_length_outer = -1.0\n")), "mesh.edge_length_outer");
  EXPECT_EQ(error_key(annulus_case("edge_length_outer = 0.0\n")), "mesh.edge_length_outer");
  EXPECT_EQ(error_key(annulus_case("edge_length_outer = 80.0\n")), "mesh.edge_length_outer");
  EXPECT_EQ(error_key(annulus_case("edge_length_outer = 30.0\n")),  // grades 0.58 > 0.3
            "mesh.edge_length_outer");
  EXPECT_EQ(error_key(R"([mesh]
generator = "tube"
radius = 5.0
length = 20.0
edge_length = 1.0
edge_length_outer = 2.0
[material]
kB = 30.0
)"),
            "mesh.edge_length_outer");
}

}  // namespace
}  // namespace memshell::scene
