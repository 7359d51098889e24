// Quadrature over the subdivision rings at extraordinary vertices (quadrature.h):
//  - ring_rule() is a partition of the reference triangle: exact for polynomials up to the
//    base rule's degree, points inside, 3 depth + 1 copies of the base rule;
//  - ring_depth() is 0 at regular vertices and grows as the tolerance shrinks and with
//    the valence (the slower the corner's Gauss image shrinks);
//  - Gauss-Bonnet int K dA = 2 pi chi holds to 1e-10 relative on closed meshes with
//    extraordinary vertices (icosphere, cube sphere, jittered icosphere, random Delaunay
//    sphere, a genus-2 slab, a torus with random edge flips) once the rings are resolved,
//    and does not without them (depth 0);
//  - int H^2 dA of a sphere still converges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "memshell/core/error.h"
#include "memshell/discretisation/loop_basis.h"
#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/generator_spec.h"
#include "memshell/mesh/generators.h"
#include "discretisation/genus2_test_mesh.h"

namespace memshell::discretisation {
namespace {

constexpr double pi = std::numbers::pi;

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

TEST(RingQuadrature, RingRuleIsACompositeOfTheBaseRule) {
  for (int points : {6, 16}) {
    const TriangleRule base = triangle_rule(points);
    for (int depth : {0, 1, 3, 12}) {
      const TriangleRule r = ring_rule(base, depth);
      ASSERT_EQ(r.size(), base.size() * (3 * depth + 1));
      EXPECT_EQ(r.degree, base.degree);
      double sum = 0.0, nearest = 1.0;
      for (int q = 0; q < r.size(); ++q) {
        EXPECT_GT(r.weights[q], 0.0);
        EXPECT_GE(r.points[q].x(), 0.0);
        EXPECT_GE(r.points[q].y(), 0.0);
        EXPECT_LE(r.points[q].sum(), 1.0 + 1e-15);
        sum += r.weights[q];
        nearest = std::min(nearest, r.points[q].sum());
      }
      EXPECT_NEAR(sum, 0.5, 1e-14);
      // The corner triangle of the last level holds the points nearest the vertex.
      EXPECT_LT(nearest, std::ldexp(1.0, -depth));
      EXPECT_GT(nearest, std::ldexp(1.0, -depth) / 20);
      for (int p = 0; p <= base.degree; ++p)
        for (int q = 0; p + q <= base.degree; ++q) {
          double s = 0.0;
          for (int k = 0; k < r.size(); ++k)
            s += r.weights[k] * std::pow(r.points[k].x(), p) * std::pow(r.points[k].y(), q);
          const double exact = factorial(p) * factorial(q) / factorial(p + q + 2);
          EXPECT_NEAR(s / exact, 1.0, 1e-12) << points << " points, depth " << depth;
        }
    }
  }
  EXPECT_THROW(ring_rule(triangle_rule(6), max_ring_depth + 1), Error);
}

TEST(RingQuadrature, DepthFollowsTheToleranceAndTheValence) {
  for (int n = 3; n <= max_valence; ++n) {
    if (n == 6) {
      EXPECT_EQ(ring_depth(n, 1e-12), 0);
      continue;
    }
    EXPECT_EQ(ring_depth(n, 1.0), 0);
    int previous = 0;
    for (double tol : {1e-2, 1e-4, 1e-8, 1e-12}) {
      const int d = ring_depth(n, tol);
      EXPECT_GE(d, previous) << n;
      EXPECT_GE(d, 1) << n;
      EXPECT_LE(d, max_ring_depth);
      previous = d;
    }
  }
  // Valence 5 flattens fastest (subsubdominant eigenvalue lambda^2); high valences slowest.
  EXPECT_LT(ring_depth(5, 1e-8), ring_depth(7, 1e-8));
  EXPECT_LT(ring_depth(7, 1e-8), ring_depth(9, 1e-8));
  EXPECT_EQ(RingQuadrature{}.depth_for(6, 4), 0);
  EXPECT_EQ((RingQuadrature{1e-8, 3}).depth_for(5, 4), 3);
  EXPECT_EQ((RingQuadrature{1e-8, -1}).depth_for(5, 4), ring_depth(5, 1e-8));
  // The default matches the depth to the rule: deeper for more accurate rules.
  EXPECT_EQ(RingQuadrature{}.depth_for(7, 4), ring_depth(7, matched_ring_tolerance(4)));
  EXPECT_LT(RingQuadrature{}.depth_for(7, 4), RingQuadrature{}.depth_for(7, 14));
  EXPECT_THROW(ring_depth(5, 0.0), InputError);
}

struct ClosedMesh {
  std::string name;
  mesh::TriangleMesh mesh;
  double chi;
};

std::vector<ClosedMesh> closed_meshes() {
  std::vector<ClosedMesh> out;
  for (const char* spec : {"icosphere:R=1,level=2", "cube_sphere:R=1,n=4",
                           "icosphere:R=1,level=2,jitter=0.2,seed=5",
                           "random_sphere:R=1,n=60,separation=0.5,seed=3"})
    out.push_back({spec, mesh::generate_mesh(spec), 2.0});
  out.push_back({"torus:R=2.5,r=1,n=12,m=8,flips=0.2,seed=2",
                 mesh::generate_mesh("torus:R=2.5,r=1,n=12,m=8,flips=0.2,seed=2"), 0.0});
  out.push_back({"genus-2 slab", loop_test::genus2_slab(2, 5), -2.0});
  return out;
}

/// |int K dA - 2 pi chi| / (4 pi).
double gauss_bonnet_error(const ClosedMesh& m, const LoopSurfaceOptions& options) {
  const LoopSurface s(m.mesh, options);
  const SurfaceIntegrals r = integrate_surface(s);
  return std::abs(r.gaussian - 2 * pi * m.chi) / (4 * pi);
}

// The rings remove the singular part; what is left is the rule on each smooth sub-triangle
// (rational integrand K |a1 x a2|), so a rule of degree 14 is used here (the default
// degree-4 rule leaves 1e-6 .. 1e-5: docs/convergence.md).
TEST(RingQuadrature, GaussBonnetHoldsOnClosedMeshesWithExtraordinaryVertices) {
  LoopSurfaceOptions accurate;
  accurate.quadrature = 64;
  LoopSurfaceOptions no_rings = accurate;
  no_rings.rings.depth = 0;
  for (const ClosedMesh& m : closed_meshes()) {
    const double with = gauss_bonnet_error(m, accurate);
    const double without = gauss_bonnet_error(m, no_rings);
    std::printf("%-44s Gauss-Bonnet error: rings %.2e, depth 0 %.2e\n", m.name.c_str(), with,
                without);
    EXPECT_LT(with, 1e-10) << m.name;
    // Without the rings the same rule misses by orders of magnitude: this test would fail.
    EXPECT_GT(without, 1e-8) << m.name;
  }
}

TEST(RingQuadrature, DefaultRuleGainsFromTheRings) {
  // The default 6-point rule: rings cut the error on every mesh.
  LoopSurfaceOptions no_rings;
  no_rings.rings.depth = 0;
  for (const ClosedMesh& m : closed_meshes()) {
    const double with = gauss_bonnet_error(m, {});
    const double without = gauss_bonnet_error(m, no_rings);
    std::printf("%-44s default rule: rings %.2e, depth 0 %.2e\n", m.name.c_str(), with, without);
    EXPECT_LT(with, 0.5 * without) << m.name;
  }
}

TEST(RingQuadrature, WillmoreEnergyOfTheSphereConverges) {
  // int H^2 dA = 4 pi; the error is the discretisation's, O(h) at valence-5 vertices
  // (docs/convergence.md), and the rings keep that rate.
  double e[3];
  for (int l = 0; l < 3; ++l) {
    const LoopSurface s(mesh::icosphere(1.0, 2 + l));
    e[l] = std::abs(integrate_surface(s).willmore - 4 * pi) / (4 * pi);
  }
  std::printf("int H^2 dA error, icosphere level 2, 3, 4: %.3e %.3e %.3e\n", e[0], e[1], e[2]);
  EXPECT_GT(std::log2(e[0] / e[1]), 0.9);
  EXPECT_GT(std::log2(e[1] / e[2]), 0.9);
  EXPECT_LT(e[2], 5e-4);
}

}  // namespace
}  // namespace memshell::discretisation
