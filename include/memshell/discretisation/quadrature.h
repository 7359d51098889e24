#pragma once
// Quadrature rules for the element integrals: triangle rules on the reference
// triangle {xi1, xi2 >= 0, xi1 + xi2 <= 1} (Strang & Fix 1973; Dunavant 1985, all weights
// positive and all points inside), and Gauss-Legendre rules on [0, 1] for boundary edges.
// The default triangle rule is the one chosen by the convergence study (docs/convergence.md).
//
// Faces at an extraordinary vertex: the Loop patch is polynomial only on the subdivision
// rings around that vertex (Stam 1998; Cirak, Ortiz & Schroeder 2000), and its
// parametrisation is singular at the vertex, so one rule over the whole face does not
// converge to machine precision (Gauss-Bonnet errors of 1e-6 .. 1e-2 with a fixed rule).
// ring_rule() applies the rule on each regular sub-triangle of the rings 1..depth and on
// the remaining corner triangle; ring_depth() picks the depth from a tolerance.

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
/// (symmetric, degrees 1, 2, 4, 5, 6, 8) and 25, 36, 49, 64 (Stroud's conical products,
/// degrees 8, 10, 12, 14).
const std::vector<int>& available_triangle_rules();

/// Points of the default triangle rule (chosen in docs/convergence.md).
inline constexpr int default_triangle_rule_points = 6;
/// Points of the default Gauss-Legendre rule on boundary edges (degree 7).
inline constexpr int default_line_rule_points = 4;

/// The triangle rule with the given number of points.
/// @param[in] points  one of available_triangle_rules(); 0 selects the default.
///                    Throws memshell::InputError (key "--quadrature") otherwise.
TriangleRule triangle_rule(int points);

/// Composite rule over the subdivision rings of a face whose corner (0, 0) is an
/// extraordinary vertex. At level k = 1..depth the corner triangle of size 2^-(k-1) is
/// split into its four halves; the three that do not touch (0, 0) (regular patches after
/// k Loop steps) get `base` mapped affinely, the corner one is split again; the last
/// corner triangle (size 2^-depth) gets `base` too. depth = 0 returns `base`.
/// Points: base.size() * (3 depth + 1); weights sum to 1/2; the degree is base.degree.
/// @param[in] base   rule on the reference triangle
/// @param[in] depth  number of rings, 0 .. max_ring_depth
TriangleRule ring_rule(const TriangleRule& base, int depth);

/// Deepest ring level: its points stay far above the 2^-60 below which the exact
/// evaluation treats a point as the vertex itself (loop_subdivision_matrix.h).
inline constexpr int max_ring_depth = 48;
/// Tolerance of ring_depth() matched to a rule of the given degree: beyond it the corner
/// piece is no longer what limits the integrals, the rule on the sub-triangles is
/// (measured on random Delaunay spheres and the other closed meshes of
/// ring_quadrature_test.cpp, docs/convergence.md): 1e-4 up to degree 5 (the default 6-point
/// rule), 1e-6 up to degree 8, 1e-8 above (the 36- to 64-point rules, which reach
/// Gauss-Bonnet to 1e-10). Deeper rings would only add points.
double matched_ring_tolerance(int rule_degree);

/// How faces at extraordinary vertices are integrated.
struct RingQuadrature {
  /// ring_depth() tolerance, > 0; 0 = matched_ring_tolerance() of the face rule
  double tolerance = 0.0;
  int depth = -1;  ///< >= 0: this depth at every extraordinary vertex (studies, tests)
  /// Depth used at a vertex of this valence (0 for valence 6) with a rule of this degree.
  int depth_for(int valence, int rule_degree) const;
};

/// Number of subdivision rings after which the remaining corner triangle at a vertex of
/// the given valence may be integrated by one rule: the smallest d with
/// (mu / lambda)^(2 d) <= tolerance, where lambda = 3/8 + cos(2 pi / n) / 4 is the
/// subdominant eigenvalue of Loop's subdivision matrix and mu the largest of the
/// remaining ones, max(lambda^2, 3/8 + cos(4 pi / n) / 4, 1/8) (lambda^2 is the central
/// eigenvalue 5/8 - n beta(n) of Loop's weights; for n = 3 the second Fourier mode is the
/// subdominant pair itself and is left out). Near the vertex the patch is
/// x0 + lambda^k (tangent part) + mu^k (curvature part) on ring k, so its normal turns by
/// O((mu / lambda)^k) over the corner triangle of level k, and the Gauss image of that
/// triangle, which bounds int K dA over it and the other curvature integrals' share, is
/// O((mu / lambda)^(2 k)) of the face's (int H^2 dA over it likewise). Regular vertices
/// (n = 6) need no rings: 0. Measured (docs/convergence.md): at the default tolerance the
/// depth is no longer what limits int K dA; the rule on the sub-triangles is.
/// @param[in] valence    3 .. max_valence
/// @param[in] tolerance  > 0 (values >= 1 give 0); the result is capped at max_ring_depth
int ring_depth(int valence, double tolerance);

/// Gauss-Legendre rule with n >= 1 points on [0, 1] (Newton on the Legendre polynomial).
LineRule gauss_legendre(int n);

}  // namespace memshell::discretisation
