// The coordinate of a coat's H0 profile (scene/coat_coordinate.h) against exact values:
// on a sphere of radius R with the centre at the north pole, geodesic s = R theta and area
// coordinate s = sqrt(A/pi) = 2 R sin(theta/2) (A = 2 pi R^2 (1 - cos theta), the cap);
// on a flat disk all three coordinates are the in-plane radius.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/mesh/generators.h"
#include "memshell/scene/case_file.h"
#include "memshell/scene/case_mesh.h"
#include "memshell/scene/coat_coordinate.h"
#include "memshell/scene/scene.h"

namespace memshell::scene {
namespace {

struct Reference {
  std::vector<Eigen::Vector3d> points;
  mesh::TriangleMesh display;
};

Reference reference_of(const mesh::TriangleMesh& m) {
  const discretisation::LoopSurface s(m);
  Reference r;
  for (const auto& e : s.elements()) {
    const Eigen::MatrixX3d Xe = s.element_points(e);
    for (int q = 0; q < e.quadrature_count(); ++q) {
      const auto sp = discretisation::surface_point(discretisation::make_jet<double>(Xe, e.at(q)));
      r.points.push_back(sp.x);
    }
  }
  r.display = s.limit_mesh(2).mesh;
  return r;
}

H0Field field(H0Field::Coordinate kind, Eigen::Vector3d center) {
  H0Field f;
  f.coordinate = kind;
  f.center = center;
  f.radius = 1.0;
  return f;
}

/// Largest |s - exact| / R over the quadrature points with theta_min <= theta < theta_max.
double max_error(const Reference& r, const std::vector<double>& s, double R, double theta_min,
                 double theta_max, double (*exact)(double R, double theta)) {
  double e = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double theta = std::acos(std::clamp(r.points[i].z() / r.points[i].norm(), -1.0, 1.0));
    if (theta >= theta_min && theta < theta_max) e = std::max(e, std::abs(s[i] - exact(R, theta)) / R);
  }
  return e;
}

double geodesic_exact(double R, double theta) { return R * theta; }
double area_exact(double R, double theta) { return 2.0 * R * std::sin(0.5 * theta); }

TEST(CoatCoordinate, GeodesicAndAreaCoordinatesOnASphereConverge) {
  const double R = 10.0;
  double previous_g = 0.0, previous_a = 0.0;
  for (const int level : {2, 3}) {
    const Reference r = reference_of(mesh::icosphere(R, level));
    const Eigen::Vector3d pole(0.0, 0.0, R);
    const CoatCoordinate g(field(H0Field::Coordinate::geodesic, pole), r.display, r.points);
    const CoatCoordinate a(field(H0Field::Coordinate::area, pole), r.display, r.points);
    const double eg = max_error(r, g.at_quadrature_points(), R, 0.0, 2.5, geodesic_exact);
    // The area coordinate away from the centre (theta >= 0.6, two level-2 edges): there the
    // linearly interpolated distance is O(h^2) off; in the triangles around the centre the
    // distance is a cone, its interpolation O(h) off, and so is A there (ea_centre).
    const double ea = max_error(r, a.at_quadrature_points(), R, 0.6, 2.5, area_exact);
    const double ea_centre = max_error(r, a.at_quadrature_points(), R, 0.0, 0.6, area_exact);
    std::printf("level %d: geodesic max error %.3e R, area coordinate %.3e R (%.3e R near the centre)\n",
                level, eg, ea, ea_centre);
    // Polyhedral geodesics on the 2x2-split display mesh: O(h^2).
    EXPECT_LT(eg, level == 2 ? 1.5e-2 : 5e-3);
    EXPECT_LT(ea, level == 2 ? 1.5e-2 : 5e-3);
    EXPECT_LT(ea_centre, level == 2 ? 3e-2 : 1.5e-2);
    if (level == 3) {  // a halved edge length
      EXPECT_LT(eg, 0.35 * previous_g);
      EXPECT_LT(ea, 0.35 * previous_a);
    }
    previous_g = eg;
    previous_a = ea;
    // Other points (display vertices) get the same coordinate as the quadrature points.
    const std::vector<Eigen::Vector3d> probe{Eigen::Vector3d(R, 0.0, 0.0)};
    EXPECT_NEAR(g.at(probe)[0], R * std::acos(0.0), 2e-2 * R);
    EXPECT_NEAR(a.at(probe)[0], area_exact(R, std::acos(0.0)), 3e-2 * R);
  }
}

TEST(CoatCoordinate, OnAFlatDiskAllCoordinatesAreTheRadius) {
  const Reference r = reference_of(mesh::disk(30.0, 4.0));
  const Eigen::Vector3d c(3.0, -2.0, 0.0);
  const CoatCoordinate e(field(H0Field::Coordinate::radius, c), mesh::TriangleMesh{}, r.points);
  const CoatCoordinate g(field(H0Field::Coordinate::geodesic, c), r.display, r.points);
  const CoatCoordinate a(field(H0Field::Coordinate::area, c), r.display, r.points);
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const double exact = (r.points[i] - c).norm();
    EXPECT_NEAR(e.at_quadrature_points()[i], exact, 1e-12);
    EXPECT_NEAR(g.at_quadrature_points()[i], exact, 1e-9 * 30.0);  // flat: geodesic = chord
  }
  // The area coordinate is sqrt(A/pi) of the disk within that distance: the radius itself
  // while the disk |x - c| < s lies inside the mesh (s < 30 - |c| = 26.4); from 4 display
  // edges (8 nm) on, away from the cone at the centre.
  double worst = 0.0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const double exact = (r.points[i] - c).norm();
    if (exact > 8.0 && exact < 25.0)
      worst = std::max(worst, std::abs(a.at_quadrature_points()[i] - exact) / exact);
  }
  std::printf("flat disk: area coordinate max relative error %.3e\n", worst);
  EXPECT_LT(worst, 2e-3);
  EXPECT_TRUE(g.matches(field(H0Field::Coordinate::geodesic, c)));
  EXPECT_FALSE(g.matches(field(H0Field::Coordinate::area, c)));
  EXPECT_FALSE(g.matches(field(H0Field::Coordinate::geodesic, Eigen::Vector3d::Zero())));
}

TEST(CoatCoordinate, ProfileIsTheTanhStepOfTheCase) {
  H0Field f;
  f.radius = 10.0;
  f.width = 2.0;
  f.value_inside = 0.02;
  f.value_outside = 0.0;
  EXPECT_NEAR(coat_profile(f, 10.0), 0.01, 1e-15);
  EXPECT_NEAR(coat_profile(f, 0.0), 0.02 * 0.5 * (1.0 - std::tanh(-5.0)), 1e-15);
  f.width = 0.0;
  EXPECT_EQ(coat_profile(f, 9.999), 0.02);
  EXPECT_EQ(coat_profile(f, 10.001), 0.0);
}

TEST(CoatCoordinate, SceneEvaluatesTheCoatInTheCaseCoordinate) {
  // A sharp coat (width 0.001 nm) at the pole of a sphere of radius 10 nm, in the three
  // coordinates: at theta = 0.85 the point is 8.5 nm away along the surface and 8.25 nm in
  // a straight line, and the area coordinate 2 R sin(theta/2) is the chord length, 8.25 nm.
  const double R = 10.0, theta = 0.85;
  const std::vector<Eigen::Vector3d> probe{
      Eigen::Vector3d(R * std::sin(theta), 0.0, R * std::cos(theta))};
  auto H0_at_probe = [&](const char* coordinate, double radius) {
    const std::string text = std::string("[mesh]\ngenerator = \"icosphere\"\nradius = 10.0\nlevel = 3\n") +
                             "[material]\nkB = 20.0\n[material.H0_field]\ntype = \"disk_tanh\"\n"
                             "center = [0.0, 0.0, 10.0]\nradius = " + std::to_string(radius) +
                             "\nwidth = 0.001\nvalue_inside = 0.1\nvalue_outside = 0.0\ncoordinate = \"" +
                             coordinate + "\"\n[output]\nformats = []\n";
    const LoadedCase lc = load_case_from_string(text, "coat.toml");
    Scene scene(lc.model, build_case_mesh(lc.model, Log()), {lc.model}, Log());
    scene.apply_case(lc.model);
    return scene.H0_at(probe)[0];
  };
  // Coat "radius" 8.3: the probe is outside in the geodesic coordinate, inside in the
  // other two; radius 8.6: inside in all three.
  EXPECT_NEAR(H0_at_probe("geodesic", 8.3), 0.0, 1e-12);
  EXPECT_NEAR(H0_at_probe("area", 8.3), 0.1, 1e-12);
  EXPECT_NEAR(H0_at_probe("radius", 8.3), 0.1, 1e-12);
  EXPECT_NEAR(H0_at_probe("geodesic", 8.6), 0.1, 1e-12);
}

}  // namespace
}  // namespace memshell::scene
