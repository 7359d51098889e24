#pragma once
// The six scalars every metric or curvature density is a function of, and the analytic
// chain rule from them back to the surface jet (the fast path of pointwise_term.h).
//
// With c = a_1 x a_2 (so |c|^2 = det a), the invariants are
//   g_ab = a_a . a_b                    (covariant metric: g11, g12, g22),
//   beta_ab = -a_ab . c                 (unnormalised curvature: b_ab = beta_ab / |c|, in
//                                        surface_point.h's sign, H = +1/R on an outward sphere).
// Then det a = g11 g22 - g12^2, da = sqrt(det a), H = (g22 beta11 - 2 g12 beta12 +
// g11 beta22) / (2 (det a)^(3/2)), K da = (beta11 beta22 - beta12^2) / (det a)^(3/2): the
// bending, Gaussian, tension, area and shear-stabilisation densities are all closed-form
// functions f(s) of s = (g11, g12, g22, beta11, beta12, beta22), 6 numbers instead of the 15
// jet components a_1 .. a_22 they depend on.
//
// Why: differentiating f through the jet with Dual<2, 15> numbers forms a 120-entry Hessian
// triangle in every one of the ~40 products of surface_point (profile: 57 us of a
// 60 us bending element Hessian). Here f is differentiated with Dual<2, 6> (21-entry
// triangles, a dozen operations) and the rest is exact calculus on polynomials: for
// jet variables u,
//   df/du   = sum_s f_s ds/du,
//   d2f/du2 = J^T (d2f/ds2) J + sum_s f_s d2s/du2,   J = ds/du (6 x 15),
// where d2 g_ab/du2 are identity blocks and d2 beta_ab/du2 the constant-coefficient
// skew blocks of the triple product a_ab . (a_1 x a_2):
//   d2 T/(da_1 da_2) = E(a_ab),  d2 T/(da_1 da_ab) = -E(a_2),  d2 T/(da_2 da_ab) = E(a_1),
//   E(v)_ij = eps_ijm v_m  (E(v) w = w x v).
// Terms opt in by declaring `static constexpr InvariantUse invariants` and a member template
// `invariant_density<S>(const SurfaceInvariants<S>&, const PointContext&)`.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "memshell/discretisation/surface_point.h"
#include "memshell/physics/dual.h"

namespace memshell::physics {

/// The invariants of a jet (see the file comment; nm^2 for g, nm^3 for beta).
template <class S>
struct SurfaceInvariants {
  S g11, g12, g22;     ///< a_a . a_b
  S b11, b12, b22;     ///< -a_ab . (a_1 x a_2)
  /// det a = |a_1 x a_2|^2 (nm^4).
  S det_metric() const { return g11 * g22 - g12 * g12; }
  /// Numerator of the mean curvature: H = mean_numerator / (2 (det a)^(3/2)).
  S mean_numerator() const { return g22 * b11 - 2.0 * (g12 * b12) + g11 * b22; }
};

/// Which invariants a density reads: the metric only (g, 3 numbers; jet a_1, a_2) or the
/// metric and the curvature (all 6; jet a_1 .. a_22).
enum class InvariantUse { metric = 3, metric_and_curvature = 6 };

/// Number of invariants, and of jet variables they depend on (from jet index 3 on).
constexpr int invariant_count(InvariantUse u) { return static_cast<int>(u); }
constexpr int invariant_jet_count(InvariantUse u) { return u == InvariantUse::metric ? 6 : 15; }

/// The invariants of a jet in any scalar (the reference formulation; densities call it
/// from their density<S>() so that the Dual path and the fast path share one formula).
template <class S>
SurfaceInvariants<S> surface_invariants(const discretisation::Jet<S>& j) {
  const Eigen::Matrix<S, 3, 1> c = j.a1.cross(j.a2);
  return {j.a1.dot(j.a1), j.a1.dot(j.a2), j.a2.dot(j.a2),
          -j.a11.dot(c),  -j.a12.dot(c),  -j.a22.dot(c)};
}

/// The Dual number over the invariants in which the fast path evaluates a density.
template <int Order, InvariantUse U>
using InvariantDual = Dual<Order, invariant_count(U), 0>;

/// The invariants of a double jet as independent Dual variables 0 .. M - 1 (the
/// curvature ones are constants for InvariantUse::metric).
template <class D, InvariantUse U>
SurfaceInvariants<D> seed_invariants(const discretisation::Jet<double>& j) {
  const SurfaceInvariants<double> s = surface_invariants(j);
  SurfaceInvariants<D> d;
  d.g11 = D::variable(s.g11, 0);
  d.g12 = D::variable(s.g12, 1);
  d.g22 = D::variable(s.g22, 2);
  if constexpr (U == InvariantUse::metric_and_curvature) {
    d.b11 = D::variable(s.b11, 3);
    d.b12 = D::variable(s.b12, 4);
    d.b22 = D::variable(s.b22, 5);
  } else {
    d.b11 = D(s.b11);
    d.b12 = D(s.b12);
    d.b22 = D(s.b22);
  }
  return d;
}

namespace detail {

/// E(v)_ij = eps_ijm v_m.
inline Eigen::Matrix3d eps_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d e;
  e << 0.0, v.z(), -v.y(), -v.z(), 0.0, v.x(), v.y(), -v.x(), 0.0;
  return e;
}

/// The Jacobian ds/du of the invariants with respect to the active jet variables
/// (a_1, a_2[, a_11, a_12, a_22]), M x Nj.
template <InvariantUse U>
Eigen::Matrix<double, invariant_count(U), invariant_jet_count(U)> invariant_jacobian(
    const discretisation::Jet<double>& j) {
  constexpr int M = invariant_count(U), Nj = invariant_jet_count(U);
  Eigen::Matrix<double, M, Nj> Jc = Eigen::Matrix<double, M, Nj>::Zero();
  Jc.template block<1, 3>(0, 0) = 2.0 * j.a1.transpose();
  Jc.template block<1, 3>(1, 0) = j.a2.transpose();
  Jc.template block<1, 3>(1, 3) = j.a1.transpose();
  Jc.template block<1, 3>(2, 3) = 2.0 * j.a2.transpose();
  if constexpr (U == InvariantUse::metric_and_curvature) {
    const Eigen::Vector3d c = j.a1.cross(j.a2);
    const Eigen::Vector3d* A[3] = {&j.a11, &j.a12, &j.a22};
    for (int k = 0; k < 3; ++k) {
      // beta_k = -A_k . (a_1 x a_2) = -a_1 . (a_2 x A_k) = -a_2 . (A_k x a_1)
      Jc.template block<1, 3>(3 + k, 0) = -j.a2.cross(*A[k]).transpose();
      Jc.template block<1, 3>(3 + k, 3) = -A[k]->cross(j.a1).transpose();
      Jc.template block<1, 3>(3 + k, 6 + 3 * k) = -c.transpose();
    }
  }
  return Jc;
}

/// Jet gradient of f: G = J^T f_s.
template <InvariantUse U, int Order>
Eigen::Matrix<double, invariant_jet_count(U), 1> invariant_gradient(
    const Eigen::Matrix<double, invariant_count(U), invariant_jet_count(U)>& Jc,
    const InvariantDual<Order, U>& f) {
  return Jc.transpose() * f.g;
}

/// Jet Hessian of f (full, exactly symmetric): J^T f_ss J + sum_s f_s d2s/du2.
template <InvariantUse U>
Eigen::Matrix<double, invariant_jet_count(U), invariant_jet_count(U)> invariant_hessian(
    const discretisation::Jet<double>& j,
    const Eigen::Matrix<double, invariant_count(U), invariant_jet_count(U)>& Jc,
    const InvariantDual<2, U>& f) {
  constexpr int M = invariant_count(U), Nj = invariant_jet_count(U);
  const Eigen::Matrix<double, M, M> Fs = f.h.full();
  const Eigen::Matrix<double, M, Nj> FJ = Fs * Jc;
  Eigen::Matrix<double, Nj, Nj> F = Jc.transpose() * FJ;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  // metric: d2 g11 = 2 I (a1, a1), d2 g12 = I (a1, a2) + I (a2, a1), d2 g22 = 2 I (a2, a2)
  F.template block<3, 3>(0, 0) += (2.0 * f.g[0]) * I;
  F.template block<3, 3>(0, 3) += f.g[1] * I;
  F.template block<3, 3>(3, 0) += f.g[1] * I;
  F.template block<3, 3>(3, 3) += (2.0 * f.g[2]) * I;
  if constexpr (U == InvariantUse::metric_and_curvature) {
    const Eigen::Vector3d* A[3] = {&j.a11, &j.a12, &j.a22};
    const Eigen::Matrix3d E1 = eps_matrix(j.a1), E2 = eps_matrix(j.a2);
    Eigen::Matrix3d E12 = Eigen::Matrix3d::Zero();  // sum_k f_bk E(A_k)
    for (int k = 0; k < 3; ++k) {
      // beta_k = -T_k: its second derivatives carry the factor -f_bk.
      const double fb = -f.g[3 + k];
      E12 += fb * eps_matrix(*A[k]);
      const int ak = 6 + 3 * k;
      const Eigen::Matrix3d m1 = -fb * E2;  // (a1, A_k)
      const Eigen::Matrix3d m2 = fb * E1;   // (a2, A_k)
      F.template block<3, 3>(0, ak) += m1;
      F.template block<3, 3>(ak, 0) += m1.transpose();
      F.template block<3, 3>(3, ak) += m2;
      F.template block<3, 3>(ak, 3) += m2.transpose();
    }
    F.template block<3, 3>(0, 3) += E12;
    F.template block<3, 3>(3, 0) += E12.transpose();
  }
  return F;
}

}  // namespace detail
}  // namespace memshell::physics
