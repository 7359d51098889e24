// Symmetric triangle rules, tabulated in barycentric orbits (Dunavant 1985, Table I; the
// 6-point degree-4 rule is also Strang & Fix's). Each orbit is expanded into its 1, 3 or
// 6 permutations; Dunavant's weights sum to 1 and are scaled by the triangle area 1/2.
#include "memshell/discretisation/quadrature.h"

#include <cmath>
#include <numbers>
#include <string>

#include "memshell/core/error.h"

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

}  // namespace

const std::vector<int>& available_triangle_rules() {
  static const std::vector<int> sizes{1, 3, 6, 7, 12, 16};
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
    default:
      throw InputError("no symmetric triangle rule with " + std::to_string(points) +
                           " points (available: 1, 3, 6, 7, 12, 16)",
                       "", "--quadrature");
  }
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
