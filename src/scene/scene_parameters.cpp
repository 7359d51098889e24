// The numbers of a continuation step (scene_parameters.h).
#include "memshell/scene/scene_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "memshell/core/error.h"

namespace memshell::scene {

namespace {

/// The members of p as pointers, in visit_parameters order.
template <class P, class D, class V>
void members(P& p, std::vector<D*>& scalars, std::vector<V*>& vectors) {
  visit_parameters(p, [&](auto& x) { scalars.push_back(&x); },
                   [&](auto& v) { vectors.push_back(&v); });
}

}  // namespace

SceneParameters interpolate(const SceneParameters& a, const SceneParameters& b, double t) {
  auto lerp = [t](double x, double y) { return x + t * (y - x); };
  SceneParameters r;
  std::vector<double*> rs;
  std::vector<std::vector<double>*> rv;
  std::vector<const double*> as, bs;
  std::vector<const std::vector<double>*> av, bv;
  members(r, rs, rv);
  members(a, as, av);
  members(b, bs, bv);
  for (std::size_t k = 0; k < rs.size(); ++k) *rs[k] = lerp(*as[k], *bs[k]);
  for (std::size_t k = 0; k < rv.size(); ++k) {
    const std::vector<double>&x = *av[k], &y = *bv[k];
    MEMSHELL_ASSERT(x.size() == y.size(), "parameter sizes differ");
    rv[k]->resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) (*rv[k])[i] = lerp(x[i], y[i]);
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
  std::vector<const double*> as, bs;
  std::vector<const std::vector<double>*> av, bv;
  members(a, as, av);
  members(b, bs, bv);
  std::vector<double> xs, ys;  // the scalars, compared as one kind
  for (std::size_t k = 0; k < as.size(); ++k) {
    xs.push_back(*as[k]);
    ys.push_back(*bs[k]);
  }
  check(xs, ys);
  for (std::size_t k = 0; k < av.size(); ++k) check(*av[k], *bv[k]);
  return worst;
}

}  // namespace memshell::scene
