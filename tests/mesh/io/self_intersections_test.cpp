// Self-intersection test (CGAL PMP): clean closed meshes have none; an icosphere with one
// vertex pushed through the far side has intersecting pairs, each with a point that lies
// on both of its faces, and the faces of the pushed vertex are among them.
#include "memshell/mesh/io/self_intersections.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>

#include "memshell/core/error.h"
#include "memshell/mesh/generators.h"

namespace memshell::mesh::io {
namespace {

// Distance from p to the triangle's plane and whether p's projection lies inside it
// (with a relative slack).
bool on_triangle(const TriangleMesh& m, FaceId f, const Eigen::Vector3d& p, double tol) {
  const Face& t = m.faces[f];
  const Eigen::Vector3d a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  if (std::abs(n.dot(p - a)) / area2 > tol) return false;
  const double u = n.dot((c - b).cross(p - b)) / (area2 * area2);
  const double v = n.dot((a - c).cross(p - c)) / (area2 * area2);
  const double w = n.dot((b - a).cross(p - a)) / (area2 * area2);
  return u > -tol && v > -tol && w > -tol;
}

TEST(SelfIntersections, CleanClosedMeshesHaveNone) {
  for (const TriangleMesh& m : {icosphere(1.0, 3), cube_sphere(2.0, 6), torus(2.0, 0.7, 24, 12)}) {
    const SelfIntersections s = find_self_intersections(m);
    EXPECT_EQ(s.count, 0u) << m.source;
    EXPECT_TRUE(s.pairs.empty());
    EXPECT_TRUE(self_intersection_problems(s, ProblemAction::reported).empty());
  }
}

TEST(SelfIntersections, VertexPushedThroughTheFarSideIsFound) {
  TriangleMesh m = icosphere(1.0, 2);
  const VertexId pushed(7);
  m.positions[pushed] *= -1.5;  // through the centre and out of the opposite side
  const SelfIntersections s = find_self_intersections(m);
  ASSERT_GT(s.count, 0u);
  ASSERT_EQ(s.pairs.size(), std::min<std::size_t>(s.count, MeshProblem::max_listed));
  bool touches_pushed = false;
  for (const SelfIntersection& p : s.pairs) {
    EXPECT_LT(p.first, p.second);
    EXPECT_TRUE(on_triangle(m, p.first, p.position, 1e-9)) << p.first << " " << p.position.transpose();
    EXPECT_TRUE(on_triangle(m, p.second, p.position, 1e-9)) << p.second << " " << p.position.transpose();
    for (FaceId f : {p.first, p.second})
      touches_pushed |= std::count(m.faces[f].begin(), m.faces[f].end(), pushed) > 0;
  }
  EXPECT_TRUE(touches_pushed);
  EXPECT_TRUE(std::is_sorted(s.pairs.begin(), s.pairs.end(), [](const auto& a, const auto& b) {
    return std::pair(a.first, a.second) < std::pair(b.first, b.second);
  }));

  const std::vector<MeshProblem> problems = self_intersection_problems(s, ProblemAction::rejected);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].kind, "self_intersection");
  EXPECT_EQ(problems[0].element_type, "face_pair");
  EXPECT_EQ(problems[0].count, s.count);
  EXPECT_EQ(problems[0].action, ProblemAction::rejected);
  EXPECT_NE(problems[0].message.find("faces " + std::to_string(s.pairs[0].first.value) + " and " +
                                     std::to_string(s.pairs[0].second.value) + " intersect at ("),
            std::string::npos)
      << problems[0].message;
}

TEST(SelfIntersections, ListedPairsAreCappedButAllCounted) {
  TriangleMesh m = icosphere(1.0, 2);
  m.positions[VertexId(7)] *= -1.5;
  const SelfIntersections all = find_self_intersections(m);
  ASSERT_GT(all.count, 1u);
  const SelfIntersections one = find_self_intersections(m, 1);
  EXPECT_EQ(one.count, all.count);
  ASSERT_EQ(one.pairs.size(), 1u);
  EXPECT_EQ(one.pairs[0].first, all.pairs[0].first);
  EXPECT_EQ(one.pairs[0].second, all.pairs[0].second);
}

TEST(SelfIntersections, NonManifoldInputIsAMeshError) {
  TriangleMesh m = icosphere(1.0, 1);
  m.faces.raw().push_back(m.faces.raw().front());  // a duplicated face: not a polygon mesh
  EXPECT_THROW(find_self_intersections(m), MeshError);
}

}  // namespace
}  // namespace memshell::mesh::io
