#pragma once
// Geometry of a surface at one point, from the jet that the Loop basis gives there:
// position x and its parametric derivatives a_alpha = x_,alpha, a_alpha,beta = x_,alpha beta.
// Kirchhoff-Love kinematics as in the source paper (Materials and Methods) and Sauer &
// Duong 2017:  n = a_1 x a_2 / |a_1 x a_2|,  a_ab = a_a . a_b,  b_ab = a_a,b . n,
// H = 1/2 a^ab b_ab,  K = det(b) / det(a),  da = sqrt(det a) dxi1 dxi2.
// Templated on the scalar so that physics kernels can differentiate through it
// (forward-mode dual numbers); nothing here knows of meshes, terms or solvers.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cmath>

namespace memshell::discretisation {

/// Position and first and second parametric derivatives at a point (current or
/// reference configuration, nm).
template <class S>
struct Jet {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  Vec3 x, a1, a2, a11, a12, a22;
};

/// Builds the jet from control points and one quadrature point's basis columns.
/// @param[in] points  n x 3 control points (nm)
/// @param[in] basis   n x 6 columns N, N_1, N_2, N_11, N_12, N_22 (see loop_basis.h)
template <class S, class PointsT, class BasisT>
Jet<S> make_jet(const PointsT& points, const BasisT& basis) {
  Jet<S> j;
  using Vec3 = typename Jet<S>::Vec3;
  j.x = Vec3::Zero();
  j.a1 = Vec3::Zero();
  j.a2 = Vec3::Zero();
  j.a11 = Vec3::Zero();
  j.a12 = Vec3::Zero();
  j.a22 = Vec3::Zero();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const Vec3 p = points.row(i).transpose().template cast<S>();
    j.x += S(basis(i, 0)) * p;
    j.a1 += S(basis(i, 1)) * p;
    j.a2 += S(basis(i, 2)) * p;
    j.a11 += S(basis(i, 3)) * p;
    j.a12 += S(basis(i, 4)) * p;
    j.a22 += S(basis(i, 5)) * p;
  }
  return j;
}

/// Derived geometry at a point. All quantities in the frame of the jet.
template <class S>
struct SurfacePoint {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat2 = Eigen::Matrix<S, 2, 2>;
  Vec3 x;           ///< position (nm)
  Vec3 a1, a2;      ///< covariant tangents a_alpha
  Vec3 normal;      ///< unit normal n (outward for closed surfaces with ccw faces)
  Mat2 metric;      ///< a_ab (nm^2)
  Mat2 metric_inv;  ///< a^ab
  Mat2 curvature;   ///< b_ab = a_a,b . n (nm)
  S area_element;   ///< sqrt(det a): da = area_element dxi1 dxi2 (nm^2)
  S H;              ///< mean curvature 1/2 a^ab b_ab (1/nm); sphere of radius R: 1/R
  S K;              ///< Gaussian curvature det(b)/det(a) (1/nm^2)
};

/// Computes the derived geometry from a jet.
/// Sign: b_ab = a_a,b . n with n outward gives H = -1/R on a sphere; memshell's
/// convention (docs/design.md) is H = +1/R for the outward normal, so H = -1/2 a^ab b_ab
/// with b_ab defined with the outward normal. We store curvature = -a_a,b . n so that
/// H = 1/2 a^ab curvature_ab holds literally, and K = det(curvature)/det(a) is unaffected.
template <class S>
SurfacePoint<S> surface_point(const Jet<S>& j) {
  using std::sqrt;
  SurfacePoint<S> p;
  p.x = j.x;
  p.a1 = j.a1;
  p.a2 = j.a2;
  const typename SurfacePoint<S>::Vec3 c = j.a1.cross(j.a2);
  p.area_element = sqrt(c.dot(c));
  p.normal = c / p.area_element;
  p.metric(0, 0) = j.a1.dot(j.a1);
  p.metric(0, 1) = j.a1.dot(j.a2);
  p.metric(1, 0) = p.metric(0, 1);
  p.metric(1, 1) = j.a2.dot(j.a2);
  const S det_a = p.metric(0, 0) * p.metric(1, 1) - p.metric(0, 1) * p.metric(0, 1);
  p.metric_inv(0, 0) = p.metric(1, 1) / det_a;
  p.metric_inv(1, 1) = p.metric(0, 0) / det_a;
  p.metric_inv(0, 1) = -p.metric(0, 1) / det_a;
  p.metric_inv(1, 0) = p.metric_inv(0, 1);
  p.curvature(0, 0) = -j.a11.dot(p.normal);
  p.curvature(0, 1) = -j.a12.dot(p.normal);
  p.curvature(1, 0) = p.curvature(0, 1);
  p.curvature(1, 1) = -j.a22.dot(p.normal);
  p.H = S(0.5) * (p.metric_inv(0, 0) * p.curvature(0, 0) +
                  S(2) * p.metric_inv(0, 1) * p.curvature(0, 1) +
                  p.metric_inv(1, 1) * p.curvature(1, 1));
  const S det_b =
      p.curvature(0, 0) * p.curvature(1, 1) - p.curvature(0, 1) * p.curvature(0, 1);
  p.K = det_b / det_a;
  return p;
}

}  // namespace memshell::discretisation
