#pragma once
// Quadrature rules for the element integrals: symmetric triangle rules on the reference
// triangle {xi1, xi2 >= 0, xi1 + xi2 <= 1} (Strang & Fix 1973; Dunavant 1985, all weights
// positive and all points inside), and Gauss-Legendre rules on [0, 1] for boundary edges.
// The default triangle rule is the one chosen by the convergence study (docs/convergence.md).

#include <vector>

#include <Eigen/Core>

namespace memshell::discretisation {

/// A rule on the reference triangle: sum_q weights[q] f(points[q]) ~ int f dxi1 dxi2.
struct TriangleRule {
  std::vector<Eigen::Vector2d> points;  ///< (xi1, xi2) of each point
  std::vector<double> weights;          ///< sum to 1/2 (the reference triangle's area)
  int degree = 0;                       ///< polynomials up to this total degree are exact
  int size() const { return static_cast<int>(weights.size()); }
};

/// A rule on [0, 1]: sum_q weights[q] f(points[q]) ~ int_0^1 f dt.
struct LineRule {
  std::vector<double> points;
  std::vector<double> weights;  ///< sum to 1
  int degree = 0;               ///< 2 n - 1
  int size() const { return static_cast<int>(weights.size()); }
};

/// Numbers of points for which triangle_rule() has a rule: 1, 3, 6, 7, 12, 16
/// (degrees 1, 2, 4, 5, 6, 8).
const std::vector<int>& available_triangle_rules();

/// Points of the default triangle rule (chosen in docs/convergence.md).
inline constexpr int default_triangle_rule_points = 6;
/// Points of the default Gauss-Legendre rule on boundary edges (degree 7).
inline constexpr int default_line_rule_points = 4;

/// The symmetric triangle rule with the given number of points.
/// @param[in] points  one of available_triangle_rules(); 0 selects the default.
///                    Throws memshell::InputError (key "--quadrature") otherwise.
TriangleRule triangle_rule(int points);

/// Gauss-Legendre rule with n >= 1 points on [0, 1] (Newton on the Legendre polynomial).
LineRule gauss_legendre(int n);

}  // namespace memshell::discretisation
