// SceneParameters (scene_parameters.h) over the entries of continuation_parameters.h:
// interpolation and the linearity check see every entry, each entry has a name, a reading and
// an application, and named access finds each one.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "memshell/core/error.h"
#include "memshell/scene/continuation_parameters.h"
#include "memshell/scene/scene_parameters.h"

namespace memshell::scene {
namespace {

// Every number of p, in entry order.
std::vector<double> numbers(const SceneParameters& p) {
  std::vector<double> out;
  for (const auto& v : p.values) out.insert(out.end(), v.begin(), v.end());
  return out;
}

// Parameters with one number per scalar entry and 3 per list, every number distinct:
// start + k * step.
SceneParameters filled(double start, double step) {
  SceneParameters p;
  double next = start;
  for (const auto& e : continuation_parameters()) {
    p.values.emplace_back(e.scalar ? 1 : 3);
    for (double& x : p.values.back()) x = next, next += step;
  }
  return p;
}

TEST(SceneParameters, EveryEntryHasANameAReadingAndAnApplication) {
  std::set<std::string> names;
  for (const auto& e : continuation_parameters()) {
    EXPECT_TRUE(names.insert(e.name).second) << e.name;
    EXPECT_NE(e.read, nullptr) << e.name;
    EXPECT_NE(e.apply, nullptr) << e.name;
  }
  for (const char* n : {"kB", "kG", "H0", "tension", "pressure", "load_values", "area_target",
                        "volume_target", "slope_angles", "rim_tensions"})
    EXPECT_TRUE(names.count(n)) << n;
  SceneParameters p = filled(1.0, 1.0);
  p["kG"] = {-7.0};
  EXPECT_EQ(p["kG"], std::vector<double>{-7.0});
  EXPECT_EQ(&p["kG"], &p.values[1]);  // continuation_parameters() order
  EXPECT_THROW(p["kappa"], Error);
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
    for (auto& v : b.values)
      for (double& x : v)
        if (i++ == k) x += 1e-3;
    const double m = parameter_mismatch(a, b);
    EXPECT_GT(m, 1e-9) << "number " << k << " not compared";
    EXPECT_LT(m, 1e-3) << "number " << k << ": relative to the largest of its kind";
  }
  SceneParameters longer = a;
  longer["load_values"].push_back(0.0);
  EXPECT_EQ(parameter_mismatch(a, longer), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace memshell::scene
