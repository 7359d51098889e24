// Meshes no other test has seen: refinement sequences of meshes that no
// other test uses, with the default (normal) fit unless noted, and the errors of
// area, int H^2 dA and int K dA (Gauss-Bonnet) against the exact values. Orders p are
// in h ~ 1/sqrt(vertices): p_i = 2 log(e_i / e_{i+1}) / log(V_{i+1} / V_i). The bounds
// are the measured orders (docs/convergence.md, "Meshes never seen") minus a margin.
//   (a) a coarse icosphere jittered once, refined by midpoint splitting + projection
//   (b) cube spheres
//   (c) random Delaunay spheres (random_sphere.h) at increasing point counts
//   (c') one random Delaunay sphere refined by midpoint splitting + projection
//   (d) a torus with random edge flips, refined by midpoint splitting + projection
//   (e) disks and annuli: area and the length of the limit rim curves
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_integrals.h"
#include "memshell/mesh/generators.h"
#include "memshell/mesh/random_sphere.h"
#include "discretisation/refine_test_mesh.h"

namespace memshell::discretisation {
namespace {

constexpr double pi = std::numbers::pi;

struct Exact {
  double area, willmore, gaussian;
};

struct Level {
  std::size_t vertices;
  double area, willmore, gaussian, rim;  // relative errors (gaussian: absolute / 4 pi)
  double amplification;
};

struct Study {
  std::string name;
  std::vector<Level> levels;
  double order(double Level::*f, std::size_t i) const {
    const Level &a = levels[i], &b = levels[i + 1];
    return 2.0 * std::log(a.*f / b.*f) / std::log(static_cast<double>(b.vertices) / a.vertices);
  }
  /// Order over the whole sequence (first to last level): robust to one noisy pair.
  double total_order(double Level::*f) const {
    const Level &a = levels.front(), &b = levels.back();
    return 2.0 * std::log(a.*f / b.*f) / std::log(static_cast<double>(b.vertices) / a.vertices);
  }
  double min_order(double Level::*f) const {
    double p = 1e9;
    for (std::size_t i = 0; i + 1 < levels.size(); ++i) p = std::min(p, order(f, i));
    return p;
  }
  void print() const {
    for (std::size_t i = 0; i < levels.size(); ++i) {
      const Level& l = levels[i];
      std::printf(
          "%-28s V %6zu  area %.2e (p %5.2f)  willmore %.2e (p %5.2f)  gauss %.2e (p %5.2f)"
          "  rim %.2e (p %5.2f)  ampl %.2f\n",
          name.c_str(), l.vertices, l.area, i ? order(&Level::area, i - 1) : 0.0, l.willmore,
          i ? order(&Level::willmore, i - 1) : 0.0, l.gaussian,
          i ? order(&Level::gaussian, i - 1) : 0.0, l.rim, i ? order(&Level::rim, i - 1) : 0.0,
          l.amplification);
    }
  }
};

Study study(const std::string& name, const std::vector<mesh::TriangleMesh>& meshes,
            const Exact& exact, double exact_rim = 0.0, FitMode fit = FitMode::normal_interpolate) {
  Study st{name, {}};
  for (const auto& m : meshes) {
    LoopSurfaceOptions o;
    o.fit = fit;
    const LoopSurface s(m, o);
    const SurfaceIntegrals r = integrate_surface(s);
    Level l;
    l.vertices = m.vertex_count();
    l.area = std::abs(r.area - exact.area) / exact.area;
    l.willmore = std::abs(r.willmore - exact.willmore) / std::max(exact.willmore, 1.0);
    l.gaussian = std::abs(r.gaussian - exact.gaussian) / (4 * pi);
    l.rim = exact_rim > 0 ? std::abs(boundary_length(s) - exact_rim) / exact_rim : 0.0;
    l.amplification = s.fit_amplification();
    st.levels.push_back(l);
  }
  st.print();
  return st;
}

std::vector<mesh::TriangleMesh> refinements(
    mesh::TriangleMesh m, int levels,
    const std::function<Eigen::Vector3d(Eigen::Vector3d)>& project) {
  std::vector<mesh::TriangleMesh> out{m};
  for (int i = 1; i < levels; ++i) out.push_back(m = refine_and_project(m, project));
  return out;
}

const Exact unit_sphere{4 * pi, 4 * pi, 4 * pi};

Eigen::Vector3d onto_unit_sphere(Eigen::Vector3d x) { return x.normalized(); }

TEST(UnseenMeshes, IcosphereJitteredOnceThenRefined) {
  mesh::TriangleMesh coarse = mesh::icosphere(1.0, 2);
  mesh::jitter_vertices(coarse, 0.2, 17, mesh::JitterMode::keep_radius);
  const auto meshes = refinements(coarse, 4, onto_unit_sphere);
  const Study s = study("(a) jittered-once icosphere", meshes, unit_sphere);
  // Measured (normal fit): area p 2.7 2.8 2.7; willmore 1.1e-2 -> 9.2e-4, p 1.9 0.75 0.97
  // (total 1.2); gauss p 2.1 2.0 1.95. Exact interpolation: willmore 1.3e-1 -> 7.2e-3.
  EXPECT_GT(s.min_order(&Level::area), 2.4);
  EXPECT_GT(s.total_order(&Level::willmore), 1.1);
  EXPECT_GT(s.order(&Level::willmore, 2), 0.85);
  EXPECT_GT(s.min_order(&Level::gaussian), 1.6);  // with the rings: 2.2, 2.0, 1.76
  EXPECT_LT(s.levels.back().willmore, 1.2e-3);
  const Study i = study("(a) interpolate", meshes, unit_sphere, 0.0, FitMode::interpolate);
  EXPECT_LT(s.levels.back().willmore, 0.2 * i.levels.back().willmore);
}

TEST(UnseenMeshes, CubeSpheres) {
  std::vector<mesh::TriangleMesh> meshes;
  for (const int n : {4, 8, 16, 32}) meshes.push_back(mesh::cube_sphere(1.0, n));
  const Study s = study("(b) cube sphere", meshes, unit_sphere);
  // Measured (normal fit): area p 2.8 2.9 2.7; willmore 6.8e-3 -> 4.1e-4, p 1.25 1.45 1.4;
  // gauss p 1.6 1.9 2.0. Exact interpolation: willmore 6.0e-2 -> 4.4e-3, p 1.4 1.2 1.2.
  EXPECT_GT(s.min_order(&Level::area), 2.5);
  EXPECT_GT(s.min_order(&Level::willmore), 1.15);
  // Gauss-Bonnet: what the ring quadrature leaves is the 6-point rule's error on the
  // smooth sub-triangles, without a clean order (ring_quadrature_test.cpp); bounded.
  for (const Level& l : s.levels) EXPECT_LT(l.gaussian, 5e-5);  // measured <= 1.4e-5
  EXPECT_LT(s.levels.back().willmore, 5e-4);
}

TEST(UnseenMeshes, RandomDelaunaySpheres) {
  // A fresh random mesh at every size: a fixed density of extraordinary vertices and an
  // irregular parametrisation at every scale (as jitter redone per level). Measured:
  //  normal fit:      area p 2.1 2.4 (sep 0.5), 2.1 2.2 (sep 0); willmore 0.07-0.08
  //                   (sep 0.5) and 0.22-0.25 (sep 0) at every size: no convergence (each
  //                   extraordinary vertex costs O(h^2) and there are O(1/h^2) of them,
  //                   docs/convergence.md); gauss 3e-4..1e-3 (x 4 pi) with one rule per
  //                   face, 1.2e-5 with the ring quadrature.
  //  control fit:     area p 2.0 2.0 (both separations); willmore 0.12 (sep 0.5) and 0.31
  //                   (sep 0) at every size; gauss 1e-3..2e-3 (x 4 pi), no order.
  //  interpolate fit: diverges (willmore 1.6, 11, 550 for sep 0.5), area p 2.6 3.0 for
  //                   sep 0.5 only; fit_amplification > 1 flags every one of these meshes.
  for (const double separation : {0.5, 0.0}) {
    std::vector<mesh::TriangleMesh> meshes;
    for (const int n : {250, 1000, 4000})
      meshes.push_back(mesh::random_delaunay_sphere(1.0, n, 21, separation));
    const std::string name = "(c) random sphere sep " + std::to_string(separation).substr(0, 3);
    const Study c = study(name + " control", meshes, unit_sphere, 0.0, FitMode::control);
    EXPECT_GT(c.min_order(&Level::area), 1.9);
    for (const Level& l : c.levels) {
      EXPECT_LT(l.willmore, separation > 0 ? 0.14 : 0.35);
      EXPECT_LT(l.gaussian, 2.5e-3);
    }
    const Study nf = study(name + " normal", meshes, unit_sphere);
    EXPECT_GT(nf.min_order(&Level::area), 1.95);
    for (const Level& l : nf.levels) {
      EXPECT_LT(l.willmore, separation > 0 ? 0.1 : 0.27);
      EXPECT_LT(l.willmore, 0.8 * c.levels.front().willmore);  // below the control fit
      EXPECT_LT(l.amplification, 0.3);
    }
    const Study i = study(name + " interpolate", meshes, unit_sphere, 0.0, FitMode::interpolate);
    for (const Level& l : i.levels)
      EXPECT_GT(l.amplification, 1.0) << "the energy warning must fire";
    if (separation > 0) {
      // 2.6 3.0 with one rule per face; 2.26 2.8 with the ring quadrature, which resolves
      // the folded net's Jacobian near the extraordinary vertices.
      EXPECT_GT(i.min_order(&Level::area), 2.2);
    }
  }
}

TEST(UnseenMeshes, RandomDelaunaySphereRefined) {
  // One random Delaunay sphere (never seen: fresh seed), refined by midpoint splitting +
  // projection: its extraordinary vertices stay a fixed set while h halves, as for (a).
  // Measured, V = 250 -> 15874:
  //  normal fit:  area 4.8e-3 -> 1.5e-5 (p 2.5 2.8 3.0); willmore 8.6e-2 -> 9.5e-3
  //               (p 1.3 0.9 1.0); gauss 1.6e-4 -> 3.5e-5 (p -2.3 2.3 2.3)
  //  control fit: area p 1.85 1.9 1.95; willmore 0.14 -> 1.4e-2 (p 1.4 0.9 0.96)
  //  interpolate: willmore 27 -> 2.4e4 (diverges: the control net folds; the limit points
  //               are forced O(h) sideways at every level), fit_amplification 0.9 -> 0.68
  const mesh::TriangleMesh coarse = mesh::random_delaunay_sphere(1.0, 250, 37, 0.5);
  const auto meshes = refinements(coarse, 4, onto_unit_sphere);
  const Study s = study("(c') random sphere refined", meshes, unit_sphere);
  EXPECT_GT(s.min_order(&Level::area), 2.3);
  EXPECT_GT(s.total_order(&Level::willmore), 0.95);
  EXPECT_GT(s.order(&Level::willmore, 2), 0.85);
  // Gauss-Bonnet: what the ring quadrature leaves is the 6-point rule's error on the
  // smooth sub-triangles, without a clean order (ring_quadrature_test.cpp); bounded.
  for (const Level& l : s.levels) EXPECT_LT(l.gaussian, 1e-4);  // measured <= 3.4e-5
  EXPECT_LT(s.levels.back().willmore, 1.1e-2);
  const Study c =
      study("(c') random sphere refined control", meshes, unit_sphere, 0.0, FitMode::control);
  EXPECT_GT(c.min_order(&Level::area), 1.8);
  EXPECT_GT(c.total_order(&Level::willmore), 0.95);
  const Study i = study("(c') interpolate", meshes, unit_sphere, 0.0, FitMode::interpolate);
  EXPECT_GT(i.levels.back().willmore, 100.0);  // the fold: why "interpolate" is not the default
  for (const Level& l : i.levels) EXPECT_GT(l.amplification, 0.3) << "the fit warning must fire";
}

TEST(UnseenMeshes, TorusWithRandomFlipsRefined) {
  const double R = 2.5, r = 1.0;
  const Exact exact{4 * pi * pi * R * r, pi * pi * R * R / (r * std::sqrt(R * R - r * r)), 0.0};
  mesh::TriangleMesh coarse = mesh::torus(R, r, 30, 12);
  mesh::random_edge_flips(coarse, 0.2, 23);
  const auto onto_torus = [&](Eigen::Vector3d x) {
    const Eigen::Vector3d c = R * Eigen::Vector3d(x.x(), x.y(), 0).normalized();
    return Eigen::Vector3d(c + r * (x - c).normalized());
  };
  const auto meshes = refinements(coarse, 4, onto_torus);
  // Measured (normal fit): area 8.0e-4 -> 3.5e-6, p 2.4 2.6 2.8; willmore 7.8e-3 -> 7.4e-4,
  // p 0.7 1.5 1.2; gauss p 0.0 2.0 2.0. Exact interpolation: willmore 1.0e-1 -> 1.0e-2.
  const Study i = study("(d) flipped torus normal", meshes, exact);
  EXPECT_LT(i.levels.back().willmore, 1e-3);
  EXPECT_GT(i.total_order(&Level::area), 1.7);
  EXPECT_GT(i.order(&Level::area, 2), 1.9);
  EXPECT_GT(i.total_order(&Level::willmore), 0.9);
  EXPECT_GT(i.order(&Level::willmore, 2), 0.85);
  EXPECT_GT(i.total_order(&Level::gaussian), 0.9);
  EXPECT_GT(i.order(&Level::gaussian, 2), 1.8);
  // Measured (control): area p 1.95 1.98 1.99; willmore p 1.8 1.7 1.6; gauss p 0.2 2.0 2.0.
  const Study c = study("(d) flipped torus control", meshes, exact, 0.0, FitMode::control);
  EXPECT_GT(c.min_order(&Level::area), 1.9);
  EXPECT_GT(c.min_order(&Level::willmore), 1.4);
  EXPECT_GT(c.order(&Level::gaussian, 2), 1.8);
}

TEST(UnseenMeshes, DisksAndAnnuli) {
  std::vector<mesh::TriangleMesh> disks, annuli;
  for (const double h : {0.2, 0.1, 0.05, 0.025}) {
    disks.push_back(mesh::disk(1.0, h));
    mesh::jitter_vertices(disks.back(), 0.2, 29);
  }
  for (const double h : {0.15, 0.075, 0.0375, 0.01875})
    annuli.push_back(mesh::annulus(0.4, 1.0, h));
  // Measured: disk area p 2.0 2.1 2.4, annulus area p 3.4 -0.3 2.5 (total 1.8: a fresh
  // unstructured mesh per level); int H^2 dA = int K dA = 0 exactly (flat limit surface).
  // Rim length: errors 5e-4 -> 1.9e-4 (disk, total p 0.5) and 6e-4 -> 1.4e-4 (annulus,
  // total p 0.7): the limit rim has O(1) tangent kinks at boundary vertices with k != 3
  // faces (tests/discretisation/boundary_basis_test.cpp), so the length converges slowly.
  const Study d = study("(e) jittered disk", disks, {pi, 0.0, 0.0}, 2 * pi);
  const Study a = study("(e) annulus", annuli, {pi * (1.0 - 0.16), 0.0, 0.0}, 2 * pi * 1.4);
  EXPECT_GT(d.min_order(&Level::area), 1.8);
  EXPECT_GT(a.total_order(&Level::area), 1.6);
  for (const Study* s : {&d, &a}) {
    EXPECT_GT(s->total_order(&Level::rim), 0.3);
    for (const Level& l : s->levels) {
      EXPECT_LT(l.rim, 7e-4);
      EXPECT_LT(l.willmore, 1e-20);
      EXPECT_LT(l.gaussian, 1e-20);
    }
  }
}

TEST(UnseenMeshes, QuasiInterpolationFitRemovesMostOfTheWiggle) {
  // FitMode::quasi_interpolate (Y = 2P - A P, loop_surface.h) against the exact
  // interpolation on irregular meshes. Measured int H^2 dA errors (finest level):
  // jittered-once icosphere 3.0e-3 vs 7.2e-3, flipped torus 2.8e-3 vs 1.0e-2, jitter
  // redone per level 3.9e-2 vs 1.4e-1, random Delaunay 0.25 vs 550; Clifford torus equal
  // (O(h^4) both).
  EXPECT_EQ(parse_fit_mode("quasi"), FitMode::quasi_interpolate);
  EXPECT_STREQ(to_string(FitMode::quasi_interpolate), "quasi");
  mesh::TriangleMesh coarse = mesh::icosphere(1.0, 2);
  mesh::jitter_vertices(coarse, 0.2, 17, mesh::JitterMode::keep_radius);
  const auto once = refinements(coarse, 3, onto_unit_sphere);
  const Study qi =
      study("quasi: jittered-once ico", once, unit_sphere, 0.0, FitMode::quasi_interpolate);
  const Study ii = study("interp: jittered-once ico", once, unit_sphere, 0.0, FitMode::interpolate);
  EXPECT_GT(qi.min_order(&Level::area), 2.3);
  EXPECT_GT(qi.total_order(&Level::willmore), 1.2);
  EXPECT_GT(qi.min_order(&Level::gaussian), 1.8);
  for (std::size_t l = 0; l < once.size(); ++l)
    EXPECT_LT(qi.levels[l].willmore, 0.5 * ii.levels[l].willmore);

  std::vector<mesh::TriangleMesh> per_level, random;
  for (int l = 3; l <= 4; ++l) {
    per_level.push_back(mesh::icosphere(1.0, l));
    mesh::jitter_vertices(per_level.back(), 0.2, 5, mesh::JitterMode::keep_radius);
  }
  for (const int n : {500, 2000}) random.push_back(mesh::random_delaunay_sphere(1.0, n, 21, 0.5));
  for (const auto* meshes : {&per_level, &random}) {
    const Study q =
        study("quasi: irregular per level", *meshes, unit_sphere, 0.0, FitMode::quasi_interpolate);
    const Study i =
        study("interp: irregular per level", *meshes, unit_sphere, 0.0, FitMode::interpolate);
    for (std::size_t l = 0; l < meshes->size(); ++l) {
      EXPECT_LT(q.levels[l].willmore, 0.4 * i.levels[l].willmore);
      EXPECT_LT(q.levels[l].willmore, 0.3);
    }
    EXPECT_GT(q.min_order(&Level::area), 2.0);
  }

  // Regular meshes keep O(h^4), and the limit approaches the vertices like (I - A)^2 P.
  const double R = std::sqrt(2.0), r = 1.0;
  std::vector<mesh::TriangleMesh> tori;
  for (const int n : {16, 32, 64}) tori.push_back(mesh::torus(R, r, n, n / 2));
  const Study t = study("quasi: Clifford torus", tori, {4 * pi * pi * R * r, 2 * pi * pi, 0.0}, 0.0,
                        FitMode::quasi_interpolate);
  EXPECT_GT(t.order(&Level::area, 1), 3.7);
  EXPECT_GT(t.order(&Level::willmore, 1), 3.7);
  std::vector<double> residual;
  LoopSurfaceOptions quasi;
  quasi.fit = FitMode::quasi_interpolate;
  for (const auto& m : tori) residual.push_back(LoopSurface(m, quasi).fit_residual());
  for (std::size_t l = 1; l < residual.size(); ++l)
    EXPECT_GT(std::log2(residual[l - 1] / residual[l]), 3.5);
}

}  // namespace
}  // namespace memshell::discretisation
