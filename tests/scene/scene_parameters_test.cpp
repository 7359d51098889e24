// SceneParameters (scene_parameters.h): interpolation and the linearity check see every
// member, through the one list visit_parameters; a member missing from that list fails the
// first test.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "memshell/scene/scene_parameters.h"

namespace memshell::scene {
namespace {

// Every number of p in visit order (scalars first, then the lists' entries).
std::vector<double> numbers(const SceneParameters& p) {
  std::vector<double> out;
  visit_parameters(p, [&](double x) { out.push_back(x); },
                   [&](const std::vector<double>& v) { out.insert(out.end(), v.begin(), v.end()); });
  return out;
}

// Parameters with lists of 3 entries, every number distinct: start + k * step.
SceneParameters filled(double start, double step) {
  SceneParameters p;
  double next = start;
  visit_parameters(p, [&](double& x) { x = next, next += step; },
                   [&](std::vector<double>& v) {
                     v.assign(3, 0.0);
                     for (double& x : v) x = next, next += step;
                   });
  return p;
}

TEST(SceneParameters, VisitListsEveryMember) {
  // The struct holds doubles and vectors only (no padding): the visited members' sizes add
  // up to the struct's exactly when none is left out.
  SceneParameters p;
  std::size_t bytes = 0;
  visit_parameters(p, [&](double& x) { bytes += sizeof x; },
                   [&](std::vector<double>& v) { bytes += sizeof v; });
  EXPECT_EQ(bytes, sizeof(SceneParameters));
}

TEST(SceneParameters, InterpolationMovesEveryNumberLinearly) {
  const SceneParameters a = filled(1.0, 0.5), b = filled(-2.0, 1.25);
  const std::vector<double> na = numbers(a), nb = numbers(b);
  for (double t : {0.0, 0.25, 1.0}) {
    const std::vector<double> r = numbers(interpolate(a, b, t));
    ASSERT_EQ(r.size(), na.size());
    for (std::size_t k = 0; k < r.size(); ++k)
      EXPECT_DOUBLE_EQ(r[k], na[k] + t * (nb[k] - na[k])) << "number " << k << " t " << t;
  }
}

TEST(SceneParameters, MismatchSeesEveryNumberRelativeToItsKind) {
  const SceneParameters a = filled(1.0, 0.5);
  EXPECT_EQ(parameter_mismatch(a, a), 0.0);
  const std::size_t n = numbers(a).size();
  for (std::size_t k = 0; k < n; ++k) {
    SceneParameters b = a;
    std::size_t i = 0;
    const auto bump = [&](double& x) {
      if (i++ == k) x += 1e-3;
    };
    visit_parameters(b, bump, [&](std::vector<double>& v) {
      for (double& x : v) bump(x);
    });
    const double m = parameter_mismatch(a, b);
    EXPECT_GT(m, 1e-9) << "number " << k << " not compared";
    EXPECT_LT(m, 1e-3) << "number " << k << ": relative to the largest of its kind";
  }
  SceneParameters longer = a;
  longer.load_values.push_back(0.0);
  EXPECT_EQ(parameter_mismatch(a, longer), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace memshell::scene
