#pragma once
// Small geometric kernels on a jet, templated on the scalar (double or Dual) so that
// densities can use only what they need instead of the full SurfacePoint (which computes
// curvatures too). Conventions as in discretisation/surface_point.h.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(); surface_point.h uses it but includes only Core

#include "memshell/discretisation/surface_point.h"

namespace memshell::physics {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;

/// a_1 x a_2 = n da/dxi (nm^2): area-weighted normal, outward for ccw faces.
template <class S>
Vec3<S> area_normal(const discretisation::Jet<S>& j) {
  return j.a1.cross(j.a2);
}

/// da / (dxi1 dxi2) = |a_1 x a_2| (nm^2).
template <class S>
S area_element(const discretisation::Jet<S>& j) {
  using std::sqrt;
  const Vec3<S> c = area_normal(j);
  return sqrt(c.dot(c));
}

/// Unit normal n = a_1 x a_2 / |a_1 x a_2|.
template <class S>
Vec3<S> unit_normal(const discretisation::Jet<S>& j) {
  const Vec3<S> c = area_normal(j);
  using std::sqrt;
  return c / sqrt(c.dot(c));
}

/// Tangent of a boundary curve xi(t) = xi0 + t d: a_alpha d^alpha (nm per unit t).
template <class S>
Vec3<S> curve_tangent(const discretisation::Jet<S>& j, const Eigen::Vector2d& d) {
  return d[0] * j.a1 + d[1] * j.a2;
}

/// ds / dt = |a_alpha d^alpha| (nm).
template <class S>
S curve_speed(const discretisation::Jet<S>& j, const Eigen::Vector2d& d) {
  using std::sqrt;
  const Vec3<S> t = curve_tangent(j, d);
  return sqrt(t.dot(t));
}

/// Covariant metric a_ab of the jet.
template <class S>
Eigen::Matrix<S, 2, 2> metric(const discretisation::Jet<S>& j) {
  Eigen::Matrix<S, 2, 2> a;
  a(0, 0) = j.a1.dot(j.a1);
  a(0, 1) = j.a1.dot(j.a2);
  a(1, 0) = a(0, 1);
  a(1, 1) = j.a2.dot(j.a2);
  return a;
}

/// Analytic jet derivatives of s x . (a_1 x a_2) (the enclosed-volume density times s;
/// volume: s = 1/3, pressure: s = -p/3): adds wg times the gradient to g[0..9) and wh
/// times the Hessian to h[0..9, 0..9) where non-null (jet variables x, a_1, a_2); returns
/// the value. With T = x . (a_1 x a_2) = eps_mij x_m a1_i a2_j and E(v)_ij = eps_ijm v_m:
///   dT/dx = a_1 x a_2,  dT/da_1 = a_2 x x,  dT/da_2 = x x a_1,
///   d2T/(dx da_1) = E(a_2),  d2T/(dx da_2) = -E(a_1),  d2T/(da_1 da_2) = E(x).
inline double add_triple_product_derivatives(const discretisation::Jet<double>& j, double s,
                                             double wg, Eigen::Matrix<double, 18, 1>* g,
                                             double wh, Eigen::Matrix<double, 18, 18>* h) {
  const Eigen::Vector3d c = j.a1.cross(j.a2);
  if (g) {
    const double k = wg * s;
    g->segment<3>(0) += k * c;
    g->segment<3>(3) += k * j.a2.cross(j.x);
    g->segment<3>(6) += k * j.x.cross(j.a1);
  }
  if (h) {
    auto E = [](const Eigen::Vector3d& v) {
      Eigen::Matrix3d e;
      e << 0.0, v.z(), -v.y(), -v.z(), 0.0, v.x(), v.y(), -v.x(), 0.0;
      return e;
    };
    const double k = wh * s;
    const Eigen::Matrix3d xa1 = k * E(j.a2), xa2 = -k * E(j.a1), a1a2 = k * E(j.x);
    h->block<3, 3>(0, 3) += xa1;
    h->block<3, 3>(3, 0) += xa1.transpose();
    h->block<3, 3>(0, 6) += xa2;
    h->block<3, 3>(6, 0) += xa2.transpose();
    h->block<3, 3>(3, 6) += a1a2;
    h->block<3, 3>(6, 3) += a1a2.transpose();
  }
  return s * j.x.dot(c);
}

}  // namespace memshell::physics
