// Convergence of limit-surface integrals to the exact values of docs/design.md, with observed
// orders from three refinement levels (h halves from level to level). The bounds are the
// measured orders (docs/convergence.md) minus a margin; see that page for the numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/generators.h"
#include "discretisation/refine_test_mesh.h"
#include "support/validation_record.h"

namespace memshell::discretisation {
namespace {

constexpr double pi = std::numbers::pi;

struct Errors {
  double area, volume, willmore, gaussian;
};

Errors errors(const mesh::TriangleMesh& m, double area, double volume, double willmore,
              double gaussian, FitMode fit = FitMode::normal_interpolate) {
  LoopSurfaceOptions options;
  options.fit = fit;
  const LoopSurface s(m, options);
  const SurfaceIntegrals r = integrate_surface(s);
  return {std::abs(r.area - area), r.volume ? std::abs(*r.volume - volume) : 0.0,
          std::abs(r.willmore - willmore), std::abs(r.gaussian - gaussian)};
}

// Orders log2(e_l / e_{l+1}) of a sequence of three levels.
struct Orders {
  Errors e[3];
  double order(double Errors::*f, int i) const { return std::log2(e[i].*f / e[i + 1].*f); }
  void print(const char* name) const {
    std::printf("%-22s area %.2e %.2e %.2e (p %.2f %.2f)  willmore %.2e %.2e %.2e (p %.2f %.2f)  "
                "gauss %.2e %.2e %.2e (p %.2f %.2f)\n",
                name, e[0].area, e[1].area, e[2].area, order(&Errors::area, 0),
                order(&Errors::area, 1), e[0].willmore, e[1].willmore, e[2].willmore,
                order(&Errors::willmore, 0), order(&Errors::willmore, 1), e[0].gaussian,
                e[1].gaussian, e[2].gaussian, order(&Errors::gaussian, 0),
                order(&Errors::gaussian, 1));
  }
};

Orders study(const std::function<mesh::TriangleMesh(int)>& make, double area, double volume,
             double willmore, double gaussian, FitMode fit = FitMode::normal_interpolate) {
  Orders o;
  for (int l = 0; l < 3; ++l) o.e[l] = errors(make(l), area, volume, willmore, gaussian, fit);
  return o;
}

mesh::TriangleMesh refined(mesh::TriangleMesh m, int times,
                           const std::function<Eigen::Vector3d(Eigen::Vector3d)>& project) {
  for (int i = 0; i < times; ++i) m = refine_and_project(m, project);
  return m;
}

TEST(SurfaceConvergence, Icosphere) {
  const double R = 2.0;
  const Orders o = study([&](int l) { return mesh::icosphere(R, l + 2); }, 4 * pi * R * R,
                         4.0 / 3.0 * pi * R * R * R, 4 * pi, 4 * pi);
  o.print("icosphere 2..4");
  EXPECT_GT(o.order(&Errors::area, 1), 2.0);
  EXPECT_GT(o.order(&Errors::volume, 1), 2.0);
  EXPECT_GT(o.order(&Errors::gaussian, 1), 1.9);
  record_validation("icosphere ∫K dA: observed order, levels 3 → 4", 2.0, "O(h²)",
                    o.order(&Errors::gaussian, 1), "icosphere levels 2..4");
  // Willmore: O(h) from the 12 valence-5 vertices (curvature there is not approximated).
  EXPECT_GT(o.order(&Errors::willmore, 1), 0.95);
  record_validation("icosphere ∫H² dA: observed order, levels 3 → 4",
                    1.0, "O(h) at valence-5 vertices", o.order(&Errors::willmore, 1),
                    "icosphere levels 2..4");
  EXPECT_LT(o.e[2].willmore / (4 * pi), 3e-3);
  EXPECT_LT(o.e[2].gaussian / (4 * pi), 1e-4);
}

TEST(SurfaceConvergence, IcosahedronNeedsTheGlobalRefinement) {
  // Level 0: every face has three extraordinary vertices; the values are coarse but finite.
  const Errors e = errors(mesh::icosphere(1.0, 0), 4 * pi, 4.0 / 3.0 * pi, 4 * pi, 4 * pi);
  EXPECT_LT(e.area / (4 * pi), 0.05);
  EXPECT_LT(e.willmore / (4 * pi), 0.05);
  EXPECT_LT(e.gaussian / (4 * pi), 0.01);
}

TEST(SurfaceConvergence, CubeSphere) {
  const Orders o = study([](int l) { return mesh::cube_sphere(1.0, 4 << l); }, 4 * pi,
                         4.0 / 3.0 * pi, 4 * pi, 4 * pi);
  o.print("cube sphere 4..16");
  EXPECT_GT(o.order(&Errors::area, 1), 1.8);
  // Gauss-Bonnet: with the ring quadrature at extraordinary vertices what is left is the
  // default 6-point rule's error on the smooth sub-triangles, without a clean order
  // (the 64-point rule reaches 1e-10: ring_quadrature_test.cpp); bounded instead.
  for (const Errors& e : o.e) EXPECT_LT(e.gaussian / (4 * pi), 2e-5);  // measured <= 1.4e-5
  EXPECT_GT(o.order(&Errors::willmore, 1), 0.8);
}

TEST(SurfaceConvergence, JitteredFlippedIcosphereRefined) {
  // A coarse irregular sphere (valences 4..8 from flips, jittered vertices), refined.
  mesh::TriangleMesh coarse = mesh::icosphere(1.0, 2);
  mesh::random_edge_flips(coarse, 0.15, 3);
  mesh::jitter_vertices(coarse, 0.25, 5, mesh::JitterMode::keep_radius);
  const auto onto_sphere = [](Eigen::Vector3d x) { return Eigen::Vector3d(x.normalized()); };
  // Control-mesh fit: interpolating this coarse mesh (valences up to 10) is ill-conditioned
  // (fit_amplification ~ 1e2, see loop_surface.h).
  const Orders o = study([&](int l) { return refined(coarse, l, onto_sphere); }, 4 * pi,
                         4.0 / 3.0 * pi, 4 * pi, 4 * pi, FitMode::control);
  o.print("jittered+flipped ico");
  EXPECT_GT(o.order(&Errors::area, 1), 1.8);
  // Gauss-Bonnet: with the ring quadrature at extraordinary vertices what is left is the
  // default 6-point rule's error on the smooth sub-triangles, without a clean order
  // (the 64-point rule reaches 1e-10: ring_quadrature_test.cpp); bounded instead.
  for (const Errors& e : o.e) EXPECT_LT(e.gaussian / (4 * pi), 1e-4);  // measured <= 2.3e-5
  EXPECT_GT(o.order(&Errors::willmore, 1), 0.8);
  // The default normal fit moves the control values only along the normals: no fold.
  const Orders n = study([&](int l) { return refined(coarse, l, onto_sphere); }, 4 * pi,
                         4.0 / 3.0 * pi, 4 * pi, 4 * pi);
  n.print("jittered+flipped normal");
  EXPECT_GT(n.order(&Errors::area, 1), 2.0);
  EXPECT_GT(n.order(&Errors::willmore, 1), 0.8);
  EXPECT_LT(n.e[2].willmore, 0.85 * o.e[2].willmore);  // measured 0.166 vs 0.217
  EXPECT_LT(n.e[2].area, 0.05 * o.e[2].area);          // 1.2e-3 vs 4.6e-2
}

TEST(SurfaceConvergence, PerturbationAtEveryLevelDoesNotConverge) {
  // Jitter or flips redone at every level (a fixed density of extraordinary vertices and
  // non-smooth parametrisation): area and Gauss-Bonnet converge, int H^2 dA levels off at
  // a relative error of a few percent (documented in docs/convergence.md).
  for (int l = 3; l <= 4; ++l) {
    mesh::TriangleMesh m = mesh::icosphere(1.0, l);
    mesh::jitter_vertices(m, 0.2, 5, mesh::JitterMode::keep_radius);
    const Errors c = errors(m, 4 * pi, 0, 4 * pi, 4 * pi, FitMode::control);
    const Errors i = errors(m, 4 * pi, 0, 4 * pi, 4 * pi, FitMode::interpolate);
    const Errors n = errors(m, 4 * pi, 0, 4 * pi, 4 * pi);
    std::printf("jittered ico level %d: willmore rel. error control %.3e interpolate %.3e "
                "normal %.3e\n", l, c.willmore / (4 * pi), i.willmore / (4 * pi), n.willmore / (4 * pi));
    EXPECT_LT(n.willmore / (4 * pi), 0.02);
    EXPECT_LT(n.area / (4 * pi), 1e-3);
    EXPECT_LT(c.willmore / (4 * pi), 0.03);
    EXPECT_LT(i.willmore / (4 * pi), 0.25);
    EXPECT_LT(i.area / (4 * pi), 1e-3);
  }
}

TEST(SurfaceConvergence, CliffordTorus) {
  const double R = std::sqrt(2.0), r = 1.0;
  const Orders o = study([&](int l) { return mesh::torus(R, r, 16 << l, 8 << l); },
                         4 * pi * pi * R * r, 2 * pi * pi * R * r * r, 2 * pi * pi, 0.0);
  o.print("Clifford torus");
  // All vertices regular: quartic box splines, O(h^4) for the normal fit (as for the exact interpolation).
  EXPECT_GT(o.order(&Errors::area, 1), 3.7);
  EXPECT_GT(o.order(&Errors::willmore, 1), 3.7);
  EXPECT_LT(o.e[2].gaussian, 1e-7);
}

TEST(SurfaceConvergence, FlippedTorusRefined) {
  const double R = 2.0, r = 1.0;
  const double willmore = pi * pi * R * R / (r * std::sqrt(R * R - r * r));
  mesh::TriangleMesh coarse = mesh::torus(R, r, 24, 12);
  mesh::random_edge_flips(coarse, 0.15, 9);
  const auto onto_torus = [&](Eigen::Vector3d x) {
    const Eigen::Vector3d c = R * Eigen::Vector3d(x.x(), x.y(), 0).normalized();
    return Eigen::Vector3d(c + r * (x - c).normalized());
  };
  const Orders o = study([&](int l) { return refined(coarse, l, onto_torus); },
                         4 * pi * pi * R * r, 2 * pi * pi * R * r * r, willmore, 0.0,
                         FitMode::control);
  o.print("flipped torus R=2 r=1");
  EXPECT_GT(o.order(&Errors::area, 1), 1.8);
  EXPECT_GT(o.order(&Errors::willmore, 1), 0.8);
  EXPECT_GT(o.order(&Errors::gaussian, 1), 1.5);
}

TEST(SurfaceConvergence, TubeWithGhostRims) {
  const double R = 1.0, L = 4.0;
  const Orders o = study([&](int l) { return mesh::tube(R, L, 0.5 / (1 << l)); }, 2 * pi * R * L,
                         0.0, pi * L / (2 * R), 0.0);
  o.print("tube");
  EXPECT_GT(o.order(&Errors::area, 1), 1.5);
  EXPECT_GT(o.order(&Errors::willmore, 1), 0.8);
}

}  // namespace
}  // namespace memshell::discretisation
