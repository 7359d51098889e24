// The numbers of a continuation step (scene_parameters.h).
#include "memshell/scene/scene_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "memshell/core/error.h"
#include "memshell/scene/continuation_parameters.h"

namespace memshell::scene {

namespace {

std::size_t index_of(std::string_view name) {
  const auto entries = continuation_parameters();
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (name == entries[k].name) return k;
  throw Error("internal error: no continuation parameter '" + std::string(name) + "'");
}

}  // namespace

std::vector<double>& SceneParameters::operator[](std::string_view name) {
  const std::size_t k = index_of(name);
  if (values.size() <= k) values.resize(continuation_parameters().size());
  return values[k];
}

const std::vector<double>& SceneParameters::operator[](std::string_view name) const {
  const std::size_t k = index_of(name);
  MEMSHELL_ASSERT(k < values.size(), "parameters without the entry " << name);
  return values[k];
}

SceneParameters interpolate(const SceneParameters& a, const SceneParameters& b, double t) {
  auto lerp = [t](double x, double y) { return x + t * (y - x); };
  MEMSHELL_ASSERT(a.values.size() == b.values.size(), "parameter sets differ");
  SceneParameters r;
  r.values.resize(a.values.size());
  for (std::size_t k = 0; k < a.values.size(); ++k) {
    const std::vector<double>&x = a.values[k], &y = b.values[k];
    MEMSHELL_ASSERT(x.size() == y.size(), "parameter sizes differ");
    r.values[k].resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) r.values[k][i] = lerp(x[i], y[i]);
  }
  return r;
}

double parameter_mismatch(const SceneParameters& a, const SceneParameters& b) {
  double worst = 0.0;
  auto check = [&](const std::vector<double>& x, const std::vector<double>& y) {
    double size = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
      size = std::max({size, std::abs(x[i]), std::abs(y[i])});
      diff = std::max(diff, std::abs(x[i] - y[i]));
    }
    if (x.size() != y.size()) diff = std::numeric_limits<double>::infinity();
    if (diff > 0.0) worst = std::max(worst, size > 0.0 ? diff / size : diff);
  };
  const auto entries = continuation_parameters();
  MEMSHELL_ASSERT(a.values.size() == entries.size() && b.values.size() == entries.size(),
                  "parameter sets of another list");
  std::vector<double> xs, ys;  // the scalars, compared as one kind
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (entries[k].scalar) {
      xs.insert(xs.end(), a.values[k].begin(), a.values[k].end());
      ys.insert(ys.end(), b.values[k].begin(), b.values[k].end());
    }
  check(xs, ys);
  for (std::size_t k = 0; k < entries.size(); ++k)
    if (!entries[k].scalar) check(a.values[k], b.values[k]);
  return worst;
}

}  // namespace memshell::scene
