// Symmetric triangle rules, tabulated in barycentric orbits (Dunavant 1985, Table I; the
// 6-point degree-4 rule is also Strang & Fix's). Each orbit is expanded into its 1, 3 or
// 6 permutations; Dunavant's weights sum to 1 and are scaled by the triangle area 1/2.
#include "memshell/discretisation/quadrature.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "memshell/core/error.h"
#include "memshell/discretisation/loop_basis.h"

namespace memshell::discretisation {
namespace {

struct Orbit {
  double a, b, c;  // barycentric coordinates (permuted)
  double w;        // weight of each point of the orbit (Dunavant normalisation: sum 1)
};

void add_orbit(TriangleRule& r, const Orbit& o) {
  // Points are (xi1, xi2) = (lambda_1, lambda_2), lambda_0 = 1 - xi1 - xi2.
  auto add = [&](double l1, double l2) {
    r.points.emplace_back(l1, l2);
    r.weights.push_back(0.5 * o.w);
  };
  const double eps = 1e-15;
  if (std::abs(o.a - o.b) < eps && std::abs(o.b - o.c) < eps) {
    add(o.a, o.b);  // centroid
  } else if (std::abs(o.b - o.c) < eps) {
    // (a, b, b): three points
    add(o.b, o.b);
    add(o.a, o.b);
    add(o.b, o.a);
  } else {
    // (a, b, c) all distinct: six points
    add(o.a, o.b);
    add(o.b, o.a);
    add(o.b, o.c);
    add(o.c, o.b);
    add(o.a, o.c);
    add(o.c, o.a);
  }
}

TriangleRule make_rule(int degree, std::initializer_list<Orbit> orbits) {
  TriangleRule r;
  r.degree = degree;
  for (const Orbit& o : orbits) add_orbit(r, o);
  return r;
}

// Stroud's conical product rule with m^2 points (Stroud 1971, sect. 2.7): the collapsed
// square (u, v) -> (u, (1 - u) v) with Gauss-Legendre in u and v; the Jacobian 1 - u is
// a polynomial, so a polynomial of total degree p becomes one of degree p + 1 in u and
// p in v, exact for p <= 2m - 2. Not symmetric, but positive weights and interior points
// for any m, where tabulated symmetric rules of higher degree are long tables.
TriangleRule conical_rule(int m) {
  const LineRule g = gauss_legendre(m);
  TriangleRule r;
  r.degree = 2 * m - 2;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < m; ++j) {
      const double u = g.points[i], v = g.points[j];
      r.points.emplace_back(u, (1.0 - u) * v);
      r.weights.push_back(g.weights[i] * g.weights[j] * (1.0 - u));
    }
  }
  return r;
}

}  // namespace

const std::vector<int>& available_triangle_rules() {
  static const std::vector<int> sizes{1, 3, 6, 7, 12, 16, 25, 36, 49, 64};
  return sizes;
}

TriangleRule triangle_rule(int points) {
  constexpr double third = 1.0 / 3.0;
  if (points == 0) points = default_triangle_rule_points;
  switch (points) {
    case 1:
      return make_rule(1, {{third, third, third, 1.0}});
    case 3:
      return make_rule(2, {{2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0, third}});
    case 6:
      return make_rule(4, {{0.108103018168070, 0.445948490915965, 0.445948490915965,
                            0.223381589678011},
                           {0.816847572980459, 0.091576213509771, 0.091576213509771,
                            0.109951743655322}});
    case 7:
      return make_rule(5, {{third, third, third, 0.225},
                           {0.059715871789770, 0.470142064105115, 0.470142064105115,
                            0.132394152788506},
                           {0.797426985353087, 0.101286507323456, 0.101286507323456,
                            0.125939180544827}});
    case 12:
      return make_rule(6, {{0.501426509658179, 0.249286745170910, 0.249286745170910,
                            0.116786275726379},
                           {0.873821971016996, 0.063089014491502, 0.063089014491502,
                            0.050844906370207},
                           {0.053145049844817, 0.310352451033784, 0.636502499121399,
                            0.082851075618374}});
    case 16:
      return make_rule(8, {{third, third, third, 0.144315607677787},
                           {0.081414823414554, 0.459292588292723, 0.459292588292723,
                            0.095091634267285},
                           {0.658861384496480, 0.170569307751760, 0.170569307751760,
                            0.103217370534718},
                           {0.898905543365938, 0.050547228317031, 0.050547228317031,
                            0.032458497623198},
                           {0.008394777409958, 0.263112829634638, 0.728492392955404,
                            0.027230314174435}});
    case 25:
      return conical_rule(5);
    case 36:
      return conical_rule(6);
    case 49:
      return conical_rule(7);
    case 64:
      return conical_rule(8);
    default:
      throw InputError("no triangle rule with " + std::to_string(points) +
                           " points (available: 1, 3, 6, 7, 12, 16, 25, 36, 49, 64)",
                       "", "--quadrature");
  }
}

namespace {

// Appends `base` mapped affinely onto the triangle (p0, p1, p2) of the reference triangle.
void add_mapped(TriangleRule& out, const TriangleRule& base, const Eigen::Vector2d& p0,
                const Eigen::Vector2d& p1, const Eigen::Vector2d& p2) {
  const Eigen::Vector2d e1 = p1 - p0, e2 = p2 - p0;
  const double jac = std::abs(e1.x() * e2.y() - e1.y() * e2.x());
  for (int q = 0; q < base.size(); ++q) {
    out.points.push_back(p0 + base.points[q].x() * e1 + base.points[q].y() * e2);
    out.weights.push_back(base.weights[q] * jac);
  }
}

}  // namespace

TriangleRule ring_rule(const TriangleRule& base, int depth) {
  if (depth < 0 || depth > max_ring_depth) {
    throw Error("ring_rule: depth " + std::to_string(depth) + " outside 0.." +
                std::to_string(max_ring_depth));
  }
  TriangleRule out;
  out.degree = base.degree;
  out.points.reserve(static_cast<std::size_t>(base.size()) * (3 * depth + 1));
  out.weights.reserve(out.points.capacity());
  // The regular sub-triangles of level k, in the corner triangle of size s = 2^-(k-1):
  // the sub-triangles j = 0, 1, 2 of loop_subdivision_matrix.h, so that the points of one
  // level lie where the subdivide-until-regular evaluation stops after k steps.
  double s = 1.0;
  for (int k = 1; k <= depth; ++k, s *= 0.5) {
    const double h = 0.5 * s;
    add_mapped(out, base, {h, 0}, {s, 0}, {h, h});
    add_mapped(out, base, {h, h}, {0, h}, {h, 0});
    add_mapped(out, base, {0, h}, {h, h}, {0, s});
  }
  add_mapped(out, base, {0, 0}, {s, 0}, {0, s});
  return out;
}

int ring_depth(int valence, double tolerance) {
  if (valence < 3 || valence > max_valence) {
    throw MeshError("ring_depth: valence " + std::to_string(valence) + " outside 3.." +
                    std::to_string(max_valence));
  }
  if (!(tolerance > 0.0)) {
    throw InputError("quadrature tolerance must be > 0, got " + std::to_string(tolerance), "",
                     "--quadrature-tolerance");
  }
  if (valence == 6 || tolerance >= 1.0) return 0;
  const double n = valence;
  const double lambda = 0.375 + 0.25 * std::cos(2.0 * std::numbers::pi / n);
  const double mu = std::max({lambda * lambda, 0.375 + 0.25 * std::cos(4.0 * std::numbers::pi / n),
                              0.125});
  // n = 3: cos(4 pi / 3) = cos(2 pi / 3), so the "second" Fourier mode is the subdominant
  // pair itself and does not count.
  const double mu_eff = valence == 3 ? std::max(lambda * lambda, 0.125) : mu;
  const double rate = 2.0 * std::log(mu_eff / lambda);  // < 0
  const int d = static_cast<int>(std::ceil(std::log(tolerance) / rate - 1e-9));
  return std::clamp(d, 0, max_ring_depth);
}

double matched_ring_tolerance(int rule_degree) {
  return rule_degree <= 5 ? 1e-4 : rule_degree <= 8 ? 1e-6 : 1e-8;
}

int RingQuadrature::depth_for(int valence, int rule_degree) const {
  if (valence == 6) return 0;
  if (depth >= 0) return std::min(depth, max_ring_depth);
  return ring_depth(valence, tolerance > 0.0 ? tolerance : matched_ring_tolerance(rule_degree));
}

LineRule gauss_legendre(int n) {
  if (n < 1) throw InputError("Gauss-Legendre rule needs n >= 1, got " + std::to_string(n));
  LineRule r;
  r.degree = 2 * n - 1;
  r.points.resize(n);
  r.weights.resize(n);
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like initial guess; roots are symmetric in [-1, 1].
    double x = std::cos(std::numbers::pi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1.0);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    // Map [-1, 1] -> [0, 1]: t = (1 - x) / 2 gives increasing t for decreasing x.
    r.points[i] = 0.5 * (1.0 - x);
    r.weights[i] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2/((1-x^2) P'^2), times 1/2
  }
  return r;
}

}  // namespace memshell::discretisation
