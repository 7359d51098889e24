// The measure registry (measure_registry.h): every type is declared once with its help and
// its evaluation, and every type that reads the whole surface gives the sphere's known
// value on the limit surface of an icosphere (R = 10 nm): area 4πR², volume 4πR³/3, H about
// 1/R, no asymmetry, no displacement from itself, no coat under a constant H0.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include "memshell/discretisation/loop_surface.h"
#include "memshell/measures/measure_input.h"
#include "memshell/measures/measure_registry.h"
#include "memshell/mesh/generators.h"

namespace {

using namespace memshell;
using measures::MeasureKind;
using measures::Selection;

TEST(MeasureRegistry, EveryTypeIsDeclaredOnceWithHelpAndAnEvaluation) {
  const auto kinds = measures::measure_kinds();
  EXPECT_EQ(kinds.size(), 16u);
  std::set<std::string> types, parameters;
  for (const MeasureKind& k : kinds) {
    EXPECT_TRUE(types.insert(k.type).second) << k.type;
    EXPECT_FALSE(k.help.empty()) << k.type;
    EXPECT_NE(k.evaluate, nullptr) << k.type;
    EXPECT_EQ(measures::find_measure_kind(kinds, k.type), &k);
    for (const auto& p : k.parameters) {
      EXPECT_FALSE(p.help.empty()) << k.type << "." << p.name;
      EXPECT_FALSE(p.default_value.empty()) << k.type << "." << p.name;
      parameters.insert(p.name);
    }
  }
  EXPECT_EQ(measures::find_measure_kind(kinds, "max_h"), nullptr);  // names are exact
  EXPECT_EQ(parameters, (std::set<std::string>{"above_base", "below_tip", "fraction", "offset",
                                               "mode"}));
}

struct Sphere {
  static constexpr double R = 10.0;
  mesh::TriangleMesh mesh = mesh::icosphere(R, 4);
  discretisation::LoopSurface surface{mesh};
  std::vector<std::vector<mesh::VertexId>> loops;
  Eigen::MatrixX3d X = surface.limit_positions();
  Eigen::MatrixX3d N = X.rowwise().normalized();
  std::vector<double> H0;
  double measure(const std::string& type, measures::MeasureRequest r = {}) const {
    const auto kinds = measures::measure_kinds();
    const MeasureKind* k = measures::find_measure_kind(kinds, type);
    EXPECT_NE(k, nullptr) << type;
    for (const auto& p : k->parameters)
      if (!r.values.count(p.name)) r.values[p.name] = std::stod(p.default_value);
    const measures::MeasureInput in(surface, mesh, loops, X, N, H0);
    return k->evaluate(in, r);
  }
};

TEST(MeasureRegistry, TheSphereHasItsKnownMeasures) {
  Sphere s;
  const double R = Sphere::R, pi = std::numbers::pi;
  EXPECT_NEAR(s.measure("area"), 4.0 * pi * R * R, 2e-3 * 4.0 * pi * R * R);
  EXPECT_NEAR(s.measure("volume"), 4.0 * pi * R * R * R / 3.0, 3e-3 * 4.0 * pi * R * R * R / 3.0);
  // The extremes of the vertices' H, which bracket 1/R (the valence-5 vertices, where the
  // Loop surface's curvature is least accurate, make the spread).
  Eigen::VectorXd H, K;
  s.surface.vertex_curvatures(H, K);
  EXPECT_EQ(s.measure("max_H"), H.maxCoeff());
  EXPECT_EQ(s.measure("min_H"), H.minCoeff());
  EXPECT_LT(s.measure("min_H"), 1.0 / R);
  EXPECT_GT(s.measure("max_H"), 1.0 / R);
  EXPECT_NEAR(s.measure("symmetry"), 0.0, 1e-6);
  EXPECT_NEAR(s.measure("axial_skewness"), 0.0, 1e-6);
  EXPECT_EQ(s.measure("displacement", {.component = measures::Component::magnitude, .vertex = 7}),
            0.0);
  EXPECT_EQ(s.measure("delta_h_median"), 0.0);  // no height span: no cut qualifies
  EXPECT_EQ(s.measure("coat_area"), 0.0);       // no H0 field
  // The tube measures about the z axis over the whole height: the mean distance from the
  // axis of a sphere's surface is πR/4 (∫ R sin θ dA / 4πR²), its section is round.
  EXPECT_NEAR(s.measure("tube_radius"), pi * R / 4.0, 1e-2 * R);
  EXPECT_NEAR(s.measure("neck_axis_ratio"), 1.0, 1e-2);
  EXPECT_NEAR(s.measure("neck_offset"), 0.0, 1e-3 * R);
}

TEST(MeasureRegistry, ReactionForceTakesTheScenesSumAsItsComponent) {
  const Sphere s;
  const Eigen::Vector3d f(1.0, -2.0, 2.0);
  measures::MeasureRequest r{.component = measures::Component::y};
  r.reaction = [&f] { return f; };
  EXPECT_EQ(s.measure("reaction_force", r), -2.0);
  r.component = measures::Component::magnitude;
  EXPECT_EQ(s.measure("reaction_force", r), 3.0);
  r.component = measures::Component::normal;  // a region has no normal: z
  EXPECT_EQ(s.measure("reaction_force", r), 2.0);
}

}  // namespace
