// Graded disk and annulus (edge length growing linearly in the radius): topology and
// rims as the uniform meshes, quality (min angle, valences), the local edge length follows
// h(r) at the inner and outer rims, fewer vertices than the uniform mesh at the fine
// size, the uniform meshes are unchanged, and bad grading is an InputError.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "memshell/core/error.h"
#include "memshell/mesh/connectivity.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/quality.h"
#include "memshell/mesh/topology.h"
#include "test_meshes.h"

namespace memshell::mesh {
namespace {

using testing::loop_containing;
using testing::named_loop_vertex;

// Mean length of the edges whose midpoint lies at a radius in [r_lo, r_hi].
double mean_edge_in_band(const TriangleMesh& m, double r_lo, double r_hi) {
  double sum = 0;
  int n = 0;
  for (const Face& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& a = m.positions[f[k]];
      const Eigen::Vector3d& b = m.positions[f[(k + 1) % 3]];
      const double r = (0.5 * (a + b)).head<2>().norm();
      if (r < r_lo || r > r_hi) continue;
      sum += (a - b).norm();
      ++n;
    }
  }
  return n ? sum / n : 0.0;
}

bool same_mesh(const TriangleMesh& a, const TriangleMesh& b) {
  if (a.vertex_count() != b.vertex_count() || a.face_count() != b.face_count()) return false;
  for (std::size_t i = 0; i < a.vertex_count(); ++i)
    if (a.positions[a.vertex(i)] != b.positions[b.vertex(i)]) return false;
  for (std::size_t f = 0; f < a.face_count(); ++f)
    if (a.faces[a.face(f)] != b.faces[b.face(f)]) return false;
  return true;
}

void expect_good_flat_mesh(const TriangleMesh& m, const Topology& t) {
  const Quality q = compute_quality(m, false);
  // Uniform meshes keep every angle above 25 degrees; graded ones (grading <= 0.3) above 20.
  EXPECT_GT(q.min_angle_deg, 20.0);
  for (const auto& [valence, count] : t.valence_histogram) {
    EXPECT_GE(valence, 3);  // boundary vertices have valence >= 3
    EXPECT_LE(valence, 9);
  }
  for (const auto& x : m.positions) EXPECT_EQ(x.z(), 0.0);
  EXPECT_GT(testing::min_normal_alignment(m, [](const Eigen::Vector3d&) {
              return Eigen::Vector3d::UnitZ().eval();
            }),
            0.999999);
}

TEST(GradedGenerators, AnnulusFollowsLinearEdgeLength) {
  struct Setup {
    double inner, outer, h0, h1;
  };
  for (const Setup& s : std::vector<Setup>{{11.0, 200.0, 1.0, 15.0},
                                           {11.0, 120.0, 2.0, 10.0},
                                           {0.3, 1.0, 0.05, 0.2},
                                           {5.0, 50.0, 6.0, 1.5},   // finer outwards
                                           {10.0, 30.0, 1.0, 7.0}}) {  // grading 0.3, the limit
    SCOPED_TRACE("annulus(" + std::to_string(s.inner) + ", " + std::to_string(s.outer) + ", " +
                 std::to_string(s.h0) + ", " + std::to_string(s.h1) + ")");
    const TriangleMesh m = annulus(s.inner, s.outer, s.h0, s.h1);
    const Connectivity c(m);
    const Topology t = compute_topology(m, c);
    ASSERT_EQ(t.boundary_loops.size(), 2u);
    EXPECT_EQ(t.euler_characteristic, 0);
    const int li = loop_containing(c, named_loop_vertex(m, "inner"));
    const int lo = loop_containing(c, named_loop_vertex(m, "outer"));
    ASSERT_GE(li, 0);
    ASSERT_GE(lo, 0);
    EXPECT_NE(li, lo);
    for (VertexId v : t.boundary_loops[li])
      EXPECT_NEAR(m.positions[v].norm(), s.inner, 1e-9 * s.outer);
    for (VertexId v : t.boundary_loops[lo])
      EXPECT_NEAR(m.positions[v].norm(), s.outer, 1e-9 * s.outer);
    expect_good_flat_mesh(m, t);
    // Rim rings hold 2 pi r / h(r) points, so the rim edges are h(r) to rounding.
    const double rim_in = 2 * std::numbers::pi * s.inner / t.boundary_loops[li].size();
    const double rim_out = 2 * std::numbers::pi * s.outer / t.boundary_loops[lo].size();
    EXPECT_NEAR(rim_in / s.h0, 1.0, 0.15);
    EXPECT_NEAR(rim_out / s.h1, 1.0, 0.1);
    // Interior edges near each rim and in the middle follow h(r) within 25 %.
    const double w = s.outer - s.inner;
    auto h_at = [&](double r) { return s.h0 + (s.h1 - s.h0) * (r - s.inner) / w; };
    const double mid = s.inner + 0.5 * w;
    EXPECT_NEAR(mean_edge_in_band(m, s.inner, s.inner + 2 * s.h0) / h_at(s.inner + s.h0), 1.0,
                0.25);
    EXPECT_NEAR(mean_edge_in_band(m, mid - 0.05 * w, mid + 0.05 * w) / h_at(mid), 1.0, 0.25);
    EXPECT_NEAR(mean_edge_in_band(m, s.outer - 2 * s.h1, s.outer) / h_at(s.outer - s.h1), 1.0,
                0.25);
    const Quality q = compute_quality(m, false);
    // Inscribed polygons: the area is off by about pi h^2 / 6 per rim.
    EXPECT_NEAR(q.area, std::numbers::pi * (s.outer * s.outer - s.inner * s.inner),
                0.6 * (s.h0 * s.h0 + s.h1 * s.h1));
    std::cout << "graded annulus " << s.inner << ".." << s.outer << " h " << s.h0 << " -> "
              << s.h1 << ": V=" << m.vertex_count() << " min angle " << q.min_angle_deg
              << " valences";
    for (const auto& [val, n] : t.valence_histogram) std::cout << " " << val << ":" << n;
    std::cout << "\n";
  }
}

TEST(GradedGenerators, DiskFineAtTheCentre) {
  for (const auto& [radius, h0, h1] :
       std::vector<std::array<double, 3>>{{100.0, 0.5, 8.0}, {1.0, 0.05, 0.2}, {50.0, 4.0, 1.0}}) {
    SCOPED_TRACE("disk(" + std::to_string(radius) + ", " + std::to_string(h0) + ", " +
                 std::to_string(h1) + ")");
    const TriangleMesh m = disk(radius, h0, h1);
    const Connectivity c(m);
    const Topology t = compute_topology(m, c);
    ASSERT_EQ(t.boundary_loops.size(), 1u);
    EXPECT_EQ(t.euler_characteristic, 1);
    ASSERT_EQ(loop_containing(c, named_loop_vertex(m, "outer")), 0);
    for (VertexId v : t.boundary_loops[0])
      EXPECT_NEAR(m.positions[v].norm(), radius, 1e-9 * radius);
    expect_good_flat_mesh(m, t);
    auto h_at = [&](double r) { return h0 + (h1 - h0) * r / radius; };
    EXPECT_NEAR(mean_edge_in_band(m, 0, 3 * h0) / h_at(1.5 * h0), 1.0, 0.25);
    EXPECT_NEAR(mean_edge_in_band(m, 0.45 * radius, 0.55 * radius) / h_at(0.5 * radius), 1.0,
                0.25);
    EXPECT_NEAR(mean_edge_in_band(m, radius - 2 * h1, radius) / h_at(radius - h1), 1.0, 0.25);
    const Quality q = compute_quality(m, false);
    EXPECT_LT(q.area, std::numbers::pi * radius * radius);
    EXPECT_NEAR(q.area, std::numbers::pi * radius * radius, 0.6 * h1 * h1);
    // Far fewer vertices than a uniform mesh at the finest size.
    if (h1 > h0) {
      EXPECT_LT(m.vertex_count(), disk(radius, h0).vertex_count() / 3);
    }
    std::cout << "graded disk R=" << radius << " h " << h0 << " -> " << h1
              << ": V=" << m.vertex_count() << " min angle " << q.min_angle_deg << "\n";
  }
}

TEST(GradedGenerators, UniformWhenOuterEdgeLengthIsZeroOrEqual) {
  EXPECT_TRUE(same_mesh(disk(1.0, 0.1, 0.0), disk(1.0, 0.1)));
  EXPECT_TRUE(same_mesh(disk(1.0, 0.1, 0.1), disk(1.0, 0.1)));
  EXPECT_TRUE(same_mesh(annulus(0.3, 1.0, 0.1, 0.1), annulus(0.3, 1.0, 0.1)));
  EXPECT_EQ(disk(1.0, 0.1).source, "disk(radius=1, target_edge_length=0.1)");
  EXPECT_EQ(annulus(1, 2, 0.1, 0.2).source,
            "annulus(inner=1, outer=2, target_edge_length=0.1, outer_edge_length=0.2)");
}

TEST(GradedGenerators, GeneratorSpecTakesHOuter) {
  EXPECT_TRUE(same_mesh(generate_mesh("annulus:r=1,R=3,h=0.1,h_outer=0.4"),
                        annulus(1.0, 3.0, 0.1, 0.4)));
  EXPECT_TRUE(same_mesh(generate_mesh("disk:R=2,h=0.1,h_outer=0.5"), disk(2.0, 0.1, 0.5)));
  auto error_key = [](const std::string& spec) {
    try {
      generate_mesh(spec);
    } catch (const InputError& e) {
      return e.key();
    }
    return std::string("no error");
  };
  EXPECT_EQ(error_key("disk:R=1,h=0.1,h_outer=-1"), "h_outer");
  EXPECT_EQ(error_key("disk:R=1,h=0.1,h_outer=2"), "h_outer");
  EXPECT_EQ(error_key("annulus:r=1,R=2,h=0.05,h_outer=0.5"), "h_outer");  // too fast
  EXPECT_EQ(error_key("tube:R=1,L=2,h=0.1,h_outer=0.2"), "h_outer");      // not a tube key
}

TEST(GradedGenerators, GeneratorSpecTakesRegularRims) {
  EXPECT_TRUE(same_mesh(generate_mesh("disk:R=2,h=0.1,regular_rims=1"), disk(2.0, 0.1, 0.0, true)));
  EXPECT_TRUE(same_mesh(generate_mesh("annulus:r=1,R=3,h=0.1,h_outer=0.4,regular_rims=1"),
                        annulus(1.0, 3.0, 0.1, 0.4, true)));
  EXPECT_FALSE(same_mesh(disk(2.0, 0.1, 0.0, true), disk(2.0, 0.1)));
  EXPECT_THROW(generate_mesh("disk:R=1,h=0.1,regular_rims=2"), InputError);
  EXPECT_THROW(generate_mesh("tube:R=1,L=2,h=0.1,regular_rims=1"), InputError);
}

TEST(GradedGenerators, BadGradingThrowsInputError) {
  EXPECT_THROW(disk(1.0, 0.1, -0.1), InputError);
  EXPECT_THROW(disk(1.0, 0.1, 1.5), InputError);       // coarser than the disk
  EXPECT_THROW(disk(1.0, 0.05, 0.5), InputError);      // grading 0.45 > 0.3
  EXPECT_THROW(annulus(1, 2, 0.05, 0.5), InputError);  // grading 0.45 > 0.3
  EXPECT_NO_THROW(annulus(1, 2, 0.05, 0.35));
}

}  // namespace
}  // namespace memshell::mesh
