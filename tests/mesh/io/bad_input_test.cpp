// Every class of broken input gives the documented error naming file and element, and
// the repairable ones are repaired with a report (clean_polygon_soup.h).
#include <gtest/gtest.h>

#include <algorithm>

#include <cstring>

#include "io_test_util.h"
#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/io/clean_polygon_soup.h"
#include "memshell/mesh/io/read_mesh.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"

namespace memshell::mesh::io {
namespace {

using test::TempDir;

/// Reads `content` as file `name` and expects a MeshError naming that file and `element`.
void expect_mesh_error(const std::string& name, const std::string& content, const std::string& element,
                       const std::string& words) {
  const TempDir dir;
  const std::string path = dir.write(name, content);
  try {
    read_mesh(path);
    ADD_FAILURE() << name << ": no exception";
  } catch (const MeshError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.element(), element) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    const std::string prefix = path + ": " + (element.empty() ? "" : element + ": ");
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
  }
}

void expect_input_error(const std::string& name, const std::string& content, const std::string& words) {
  const TempDir dir;
  const std::string path = dir.write(name, content);
  try {
    read_mesh(path);
    ADD_FAILURE() << name << ": no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

PolygonSoup soup(std::vector<Eigen::Vector3d> p, std::vector<std::vector<std::int64_t>> f) {
  PolygonSoup s;
  s.points = std::move(p);
  s.polygons = std::move(f);
  return s;
}

const MeshProblem* find(const MeshReport& r, const std::string& kind) {
  for (const auto& p : r.problems)
    if (p.kind == kind) return &p;
  return nullptr;
}

const char* kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(BadInput, NanCoordinateNamesVertex) {
  expect_mesh_error("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n", "vertex 1", "non-finite");
  expect_mesh_error("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 inf 0\n3 0 1 2\n", "vertex 2", "non-finite");
}

TEST(BadInput, OutOfRangeIndexNamesFace) {
  expect_mesh_error("range.obj", std::string(kTriangleObj) + "f 1 2 3\nf 1 2 1000000000\n", "face 1",
                    "vertex index 1000000000 is out of range (the file has 3 vertices; line 5)");
  expect_mesh_error("range.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 1000000000\n", "face 1",
                    "out of range");
  expect_mesh_error("range.ply",
                    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                    "property float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 1000000000\n",
                    "face 1", "out of range");
  const CleanResult r = clean_polygon_soup(soup({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, -1}}));
  ASSERT_TRUE(r.report.has_rejections());
  EXPECT_EQ(r.report.first_rejection()->kind, "index_out_of_range");
}

TEST(BadInput, TruncatedOffNamesMissingElement) {
  expect_mesh_error("short.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n", "vertex 2", "ends after 2 of the 4 vertices");
}

TEST(BadInput, NonManifoldEdgeNamesEdgeAndFaces) {
  // Three triangles on edge (0, 1): a "book" with three pages.
  expect_mesh_error("book.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nf 1 2 3\nf 2 1 4\nf 1 2 5\n",
                    "edge (0, 1)", "shared by 3 faces (0, 1, 2)");
}

TEST(BadInput, NonManifoldVertexNamesVertex) {
  // Two triangles touching only at vertex 0 (a bow tie).
  expect_mesh_error("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0\nv -1 -1 0\nf 1 2 3\nf 1 4 5\n",
                    "vertex 0", "separate fans");
}

TEST(BadInput, ZeroAreaFaceIsRejectedUnlessRepairing) {
  // A flat square (two triangles) plus a collinear sliver (0,0,0)-(1,0,0)-(2,0,0)... kept
  // manifold: the sliver hangs off edge (1, 0) on its own.
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0 0\nf 1 2 3\nf 1 3 4\nf 1 5 2\n";
  expect_mesh_error("sliver.obj", obj, "face 2", "zero area");
  const TempDir dir;
  const std::string path = dir.write("sliver.obj", obj);
  CleanOptions repair;
  repair.remove_degenerate = true;
  const ImportResult in = import_mesh(path, Log(), repair);
  EXPECT_EQ(in.mesh.face_count(), 2u);
  EXPECT_EQ(in.mesh.vertex_count(), 4u);  // vertex 4 is then isolated and removed
  ASSERT_NE(find(in.report, "degenerate_face"), nullptr);
  EXPECT_EQ(find(in.report, "degenerate_face")->action, ProblemAction::repaired);
  EXPECT_NE(find(in.report, "isolated_vertex"), nullptr);
}

TEST(BadInput, CollapsedFaceAfterWeldingIsDegenerate) {
  // Two corners at the same position: after welding the face has 2 distinct corners.
  const CleanResult r =
      clean_polygon_soup(soup({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 3}, {0, 1, 2}}));
  const MeshProblem* p = find(r.report, "degenerate_face");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->first_element(), "face 1");
  EXPECT_EQ(p->action, ProblemAction::rejected);
}

TEST(BadInput, NearDegenerateFaceIsReportedOnly) {
  const CleanResult r = clean_polygon_soup(soup({{0, 0, 0}, {1, 0, 0}, {0.5, 1e-3, 0}}, {{0, 1, 2}}));
  EXPECT_FALSE(r.report.has_rejections());
  const MeshProblem* p = find(r.report, "near_degenerate_face");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->first_element(), "face 0");
  EXPECT_EQ(p->action, ProblemAction::reported);
}

TEST(BadInput, DuplicateFacesAreRemoved) {
  TriangleMesh sphere = icosphere(1.0, 1);
  PolygonSoup s;
  s.points = sphere.positions.raw();
  for (const Face& f : sphere.faces) s.polygons.push_back({f[0].value, f[1].value, f[2].value});
  s.polygons.push_back(s.polygons[5]);                                  // same orientation
  s.polygons.push_back({s.polygons[7][0], s.polygons[7][2], s.polygons[7][1]});  // flipped
  const CleanResult r = clean_polygon_soup(s);
  EXPECT_FALSE(r.report.has_rejections());
  EXPECT_EQ(r.mesh.face_count(), 80u);
  const MeshProblem* p = find(r.report, "duplicate_face");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->count, 2u);
  EXPECT_EQ(p->first_element(), "face 80");
  EXPECT_EQ(p->action, ProblemAction::repaired);
  const Connectivity c(r.mesh);
  EXPECT_TRUE(compute_topology(r.mesh, c).closed);
}

TEST(BadInput, InconsistentOrientationIsRepairedAndOutward) {
  TriangleMesh sphere = icosphere(1.0, 2);
  for (std::size_t f = 0; f < sphere.face_count(); f += 3) std::swap(sphere.faces.raw()[f][1], sphere.faces.raw()[f][2]);
  PolygonSoup s;
  s.points = sphere.positions.raw();
  for (const Face& f : sphere.faces) s.polygons.push_back({f[0].value, f[1].value, f[2].value});
  const CleanResult r = clean_polygon_soup(s);
  EXPECT_FALSE(r.report.has_rejections());
  const MeshProblem* p = find(r.report, "inconsistent_orientation");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->action, ProblemAction::repaired);
  EXPECT_EQ(p->element_type, "edge");
  const Connectivity c(r.mesh);  // would throw on inconsistent orientation
  EXPECT_GT(*compute_quality(r.mesh, true).volume, 0.0);
  EXPECT_EQ(test::face_positions(r.mesh), test::face_positions(icosphere(1.0, 2)));
}

TEST(BadInput, MoebiusStripIsRejectedAsNonOrientable) {
  // Strip of n quads (2 triangles each) whose ends are glued with a half twist.
  const int n = 12;
  PolygonSoup s;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    for (int side : {-1, 1}) {
      const double w = 0.3 * side;
      s.points.emplace_back((1 + w * std::cos(t / 2)) * std::cos(t), (1 + w * std::cos(t / 2)) * std::sin(t),
                            w * std::sin(t / 2));
    }
  }
  for (int i = 0; i < n; ++i) {
    const std::int64_t a = 2 * i, b = 2 * i + 1;
    std::int64_t c = 2 * ((i + 1) % n), d = 2 * ((i + 1) % n) + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    s.polygons.push_back({a, c, b});
    s.polygons.push_back({b, c, d});
  }
  const CleanResult r = clean_polygon_soup(s);
  ASSERT_TRUE(r.report.has_rejections());
  EXPECT_EQ(r.report.first_rejection()->kind, "non_orientable");
}

TEST(BadInput, SeveralComponentsAreReported) {
  const TriangleMesh a = icosphere(1.0, 0);
  PolygonSoup s;
  for (double shift : {0.0, 5.0}) {
    const auto base = static_cast<std::int64_t>(s.points.size());
    for (const auto& p : a.positions) s.points.push_back(p + Eigen::Vector3d(shift, 0, 0));
    for (const Face& f : a.faces) s.polygons.push_back({base + f[0].value, base + f[1].value, base + f[2].value});
  }
  const CleanResult r = clean_polygon_soup(s);
  EXPECT_FALSE(r.report.has_rejections());
  const MeshProblem* p = find(r.report, "components");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->elements.size(), 2u);
  EXPECT_NE(p->message.find("2 connected components"), std::string::npos) << p->message;
}

TEST(BadInput, SelfIntersectionOnlyWhenAsked) {
  // Two triangles crossing each other, no shared vertex.
  const PolygonSoup s = soup({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0.5, 0.5, -1}, {0.5, 0.5, 1}, {3, 3, 0}},
                             {{0, 1, 2}, {3, 5, 4}});
  EXPECT_FALSE(clean_polygon_soup(s).report.has_rejections());
  CleanOptions check;
  check.check_self_intersections = true;
  const CleanResult r = clean_polygon_soup(s, check);
  ASSERT_TRUE(r.report.has_rejections());
  EXPECT_EQ(r.report.first_rejection()->kind, "self_intersection");
  EXPECT_EQ(r.report.first_rejection()->first_element(), "faces (0, 1)");
  // A clean sphere does not intersect itself.
  const TriangleMesh sphere = icosphere(1.0, 2);
  PolygonSoup ss;
  ss.points = sphere.positions.raw();
  for (const Face& f : sphere.faces) ss.polygons.push_back({f[0].value, f[1].value, f[2].value});
  EXPECT_FALSE(clean_polygon_soup(ss, check).report.has_rejections());
}

TEST(BadInput, AnAsciiStlVertexOrNormalThatIsNotThreeNumbersNamesTheLineAndFacet) {
  // assimp's reader threw here with its parser's message and leaked its meshes (found by
  // the fuzz target mesh_stl; corpus input mesh_stl_vertex_not_numbers).
  const std::string facet = " facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                            "   vertex 0 1 0\n  endloop\n endfacet\n";
  expect_mesh_error("letters.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex a b c\n",
                    "facet 0", "a vertex needs three numbers, not 'a' (line 4)");
  expect_mesh_error("short.stl", "solid x\n" + facet + " facet normal 0 0 1\n  outer loop\n   vertex 1 2\n",
                    "facet 1", "a vertex needs three numbers (line 11)");
  expect_mesh_error("normal.stl", "solid x\n facet normal 0 zero 1\n", "facet 0",
                    "a facet normal needs three numbers, not 'zero' (line 2)");
  expect_mesh_error("digits.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex "
                    "120000000000000000000000000000.0 0 0\n", "facet 0", "more than 19 digits");
  // The same facet with good numbers is read.
  const TempDir dir;
  EXPECT_EQ(read_mesh(dir.write("one.stl", "solid x\n" + facet + "endsolid x\n")).face_count(), 1u);
}

TEST(BadInput, OffFacesOfNoOrMoreThanNineCornersAreNamed) {
  // assimp skipped such a face and then read past its face array: a segmentation fault
  // when a line followed (found by the fuzz target mesh_off).
  expect_mesh_error("none.off", "OFF\n2 1 0\n0 0 0\n1 0 0\n0 1 0\n# 0 OF1 2\n", "face 0",
                    "face declares no vertices (line 5)");
  expect_mesh_error("many.off", "OFF\n2 1 0\n0 0 0\n1 0 0\n12 0 1 0 1 0 1 0 1 0 1 0 1\n#c\n",
                    "face 0", "face has 12 corners, more than the OFF reader takes (9)");
}

TEST(BadInput, OffLayoutsTheReaderMiscountsAreNamed) {
  // Each of these made assimp's count of lines differ from the file's (fuzz target mesh_off).
  expect_input_error("suffix.off", "OFF1\n 3 0\n0 0 0\n1 0 0\n0 1 0\n", "the header must be the word OFF");
  expect_input_error("two.off", "OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "three numbers");
  expect_mesh_error("blank.off", "OFF\n3 1 0\n0 0 0\n  \n1 0 0\n0 1 0\n3 0 1 2\n", "vertex 1",
                    "a blank or comment line among the vertices (line 4)");
  expect_mesh_error("comment.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n# faces\n3 0 1 2\n", "face 0",
                    "(line 6)");
  // Comments before the first vertex, empty lines and CR LF line ends are read.
  const TempDir dir;
  const std::string ok = "OFF\r\n# c\r\n4 4 0\r\n\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n\r\n0 0 1\r\n"
                         "3 1 2 3\r\n3 0 2 1\r\n3 0 3 2\r\n3 0 1 3\r\n";
  EXPECT_EQ(read_mesh(dir.write("ok.off", ok)).face_count(), 4u);
}

TEST(BadInput, AnAsciiStlLineOutsideItsGrammarIsNamed) {
  expect_mesh_error("formal.stl", "solid x\n facet formal 0 0 1\n", "facet 0",
                    "'facet' must be followed by 'normal', not 'formal' (line 2)");
  expect_mesh_error("word.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                    " ; endloop\n", "facet 0", "unexpected ';' (line 5)");
}

TEST(BadInput, OffFaceCountsAndIndicesAreUnsignedDigits) {
  // "+2" is 0 to assimp's reader, which then skips the face (fuzz target mesh_off).
  expect_mesh_error("plus.off", "OFF\n2 1 0\n0 0 0\n1 0 0\n+2 0 1\n#c\n", "face 0",
                    "cannot parse the face (line 5)");
  expect_mesh_error("plus_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 +1 2\n", "face 0",
                    "cannot parse the face (line 6)");
}

TEST(BadInput, AnAsciiStlFacetOfOtherThanThreeVerticesIsNamed) {
  expect_mesh_error("one.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n",
                    "facet 0", "the facet has 1 vertices, not 3 (line 2)");
}

TEST(BadInput, APlyElementWithoutPropertiesOrDeclaredTwiceIsRefusedAtOnce) {
  // 1e9 vertices without a property hung assimp's reader (fuzz target mesh_ply).
  expect_input_error("bare.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n",
                     "element 'vertex' declares 1000000000 entries but no property");
  expect_input_error("twice.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                     "element vertex 3\nproperty float x\nend_header\n0\n0\n0\n0\n",
                     "element 'vertex' is declared twice");
  expect_input_error("type.ply", std::string("ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\n"
                     "property float\0\0 x\nend_header\n", 92),
                     "unknown property type");
  expect_input_error("list.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar integer v\n"
                     "end_header\n3 0 1 2\n", "unknown property type 'integer'");
}

TEST(BadInput, APlyHeaderWithoutEndHeaderIsRefusedAtOnce) {
  expect_input_error("upper.ply", "pLy\nformat binary_little_endian 1.0\nproperty float z\n",
                     "no 'end_header' line");
  // assimp's reader looped without end on it (found by the fuzz target mesh_ply).
  expect_input_error("open.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nend_headr\n0 0 0\n1 0 0\n0 1 0\n",
                     "the PLY header has no 'end_header' line");
}

TEST(BadInput, UnreadableFilesAreInputErrors) {
  expect_input_error("empty.stl", "", "file is empty");
  expect_input_error("empty.obj", "", "file is empty");
  expect_input_error("mesh.xyz", "v 0 0 0\n", "unknown mesh format '.xyz'");
  // Binary STL header announcing 10 facets but holding only 60 bytes of one.
  std::string truncated(80, '\0');
  const std::uint32_t n = 10;
  truncated.append(reinterpret_cast<const char*>(&n), 4);
  truncated.append(60, '\0');
  expect_mesh_error("truncated.stl", truncated, "triangle count",
                    "declares 10 triangles (84 + 50 x 10 = 584 bytes), but the file holds 144");
  expect_input_error("garbage.ply", "this is not a ply file\n", "cannot read the mesh");
  try {
    read_mesh("/nonexistent/dir/mesh.obj");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "/nonexistent/dir/mesh.obj");
  }
}

TEST(BadInput, PlyCountsBeyondTheDataAreRejectedQuickly) {
  const std::string header =
      "property float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  // A header announcing 1e9 vertices must not make the reader allocate or loop for them.
  expect_mesh_error("huge.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\n" + header + "0 0 0\n",
                    "vertex 1", "ends after 1 of the 1000000000 vertex elements");
  std::string body(5 * 4, '\0');  // 5 of the 9 floats of three vertices, no face
  expect_mesh_error("truncated.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + header + body,
                    "", "the file is truncated");
}

TEST(BadInput, ObjLinesArePassedOverWithAReport) {
  const TempDir dir;
  const std::string path = dir.write("lines.obj", std::string(kTriangleObj) + "f 1 2 3\nl 1 2\n");
  const ImportResult in = import_mesh(path, Log());
  EXPECT_EQ(in.mesh.face_count(), 1u);
  ASSERT_NE(find(in.report, "ignored_primitives"), nullptr);
  EXPECT_EQ(std::count_if(in.report.problems.begin(), in.report.problems.end(),
                          [](const auto& p) { return p.kind == "ignored_primitives"; }),
            1);  // reported once
}

TEST(BadInput, RejectionMessageDoesNotRepeatTheElement) {
  const TempDir dir;
  const std::string path = dir.write("nan.obj", "v 0 0 0\nv 1 nan 0\nv 0 1 0\nf 1 2 3\n");
  try {
    read_mesh(path);
    FAIL() << "no exception";
  } catch (const MeshError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": vertex 1: has a non-finite coordinate (1, nan, 0)");
  }
}

TEST(BadInput, OnlyDegenerateFacesLeavesNoMesh) {
  const CleanResult r = clean_polygon_soup(soup({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{0, 1, 2}}),
                                           CleanOptions{.remove_degenerate = true});
  ASSERT_TRUE(r.report.has_rejections());
  EXPECT_EQ(r.report.first_rejection()->kind, "no_faces");
}

}  // namespace
}  // namespace memshell::mesh::io
