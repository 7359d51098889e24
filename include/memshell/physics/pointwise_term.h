#pragma once
// The one quadrature loop shared by every physics term (the pointwise density
// sits apart from the quadrature loop, after MFEM's EvalW / AssembleH split).
//
// At a quadrature point every geometric quantity is a function of the 18-number jet
// j = (x, a_1, a_2, a_11, a_12, a_22) and each jet component is linear in the element's
// control points: j_(3k+c) = sum_i B(i,k) x_(i,c), with B the n x 6 basis block of the point
// (columns N, N_1, N_2, N_11, N_12, N_22). So for a pointwise density f(j) (energy per
// unit parametric measure, i.e. it already contains da = |a_1 x a_2| dxi or ds = |a_a t^a| dt)
// and quadrature weight w:
//   E    = sum_q w f,
//   g_i  = sum_q w sum_k B(i,k) df/dj_(3k+.)                              (3-vector blocks)
//   H_ij = sum_q w sum_(k,l) B(i,k) B(j,l) d2f/dj_(3k+.) dj_(3l+.)        (3x3 blocks).
// The derivatives df/dj, d2f/dj2 are exact, from Dual numbers (dual.h). Nothing here
// allocates: all scratch is fixed-size.
//
// A term is a small class deriving from PointwiseTerm<Derived> that supplies
//   template <class S> S density(const discretisation::Jet<S>& x, const PointContext& c) const;
// for S = double, DensityDual<1, Derived>, DensityDual<2, Derived> (Dual<1>, Dual<2> unless
// the term declares which jet components it reads: `static constexpr JetUse uses`), together
// with name() and category().
//
// Fast path (surface_invariants.h): a term whose density is a function of the metric and
// curvature invariants s = (g_ab, beta_ab) declares `static constexpr InvariantUse invariants`
// and `invariant_density<S>(const SurfaceInvariants<S>&, const PointContext&)`; its gradient
// and Hessian are then formed from Dual numbers over the 3 or 6 invariants and the analytic
// chain rule through them (5-8x less work than Dual<2, 15> through surface_point). Its
// density<S>() should call invariant_density(surface_invariants(x), c), so that both paths
// evaluate one formula (the Dual path stays the reference the tests compare against).

#include <utility>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross(); surface_point.h uses it but includes only Core

#include "memshell/core/error.h"
#include "memshell/discretisation/element_basis.h"
#include "memshell/discretisation/surface_point.h"
#include "memshell/physics/dual.h"
#include "memshell/physics/surface_invariants.h"
#include "memshell/physics/term.h"

namespace memshell::physics {

/// The n x 6 basis block of one quadrature point, as ElementBasis::at returns it.
using BasisBlock = decltype(std::declval<const discretisation::ElementBasis&>().at(0));

/// What a density may read besides the current jet.
struct PointContext {
  const ElementState& state;              ///< the element (for fields: state.element)
  int q;                                  ///< quadrature point index within the element
  const BasisBlock& basis;                ///< n x 6 basis block of the point
  const discretisation::Jet<double>& X;   ///< reference jet (from state.X), nm
  int element() const { return state.element; }
  /// Boundary elements: parametric direction t of the edge (surface to the left of a_a t^a).
  const Eigen::Vector2d& edge_direction() const { return state.basis.edge_direction; }
};

/// Which jet components a density reads. A term declares it as
///   static constexpr JetUse uses = JetUse::tangents_only;
/// and its Dual numbers then carry derivatives with respect to those components only
/// (structurally zero rows and columns of the jet Hessian are never formed: bending reads
/// a1 .. a22, i.e. 15 of the 18 variables, tension and area only a1, a2, i.e. 6). Without
/// the declaration all 18 are active. A wrong declaration shows in the term's
/// finite-difference tests (the derivative of an unseeded component is missed).
enum class JetUse {
  all,                    ///< x, a1, a2, a11, a12, a22
  derivatives,            ///< a1, a2, a11, a12, a22 (curvature terms: no dependence on x)
  tangents_only,          ///< a1, a2 (metric terms: area, tension, in-plane stabilisation)
  position_and_tangents,  ///< x, a1, a2 (e.g. the enclosed volume x . (a1 x a2) / 3)
};

/// First active jet variable and number of active variables of a JetUse.
constexpr int jet_use_offset(JetUse u) {
  return u == JetUse::derivatives || u == JetUse::tangents_only ? 3 : 0;
}
constexpr int jet_use_count(JetUse u) {
  switch (u) {
    case JetUse::derivatives: return 15;
    case JetUse::tangents_only: return 6;
    case JetUse::position_and_tangents: return 9;
    default: return jet_size;
  }
}

/// The JetUse a density declares (JetUse::all when it declares none).
template <class Density>
constexpr JetUse jet_use_of() {
  if constexpr (requires { Density::uses; })
    return Density::uses;
  else
    return JetUse::all;
}

/// True if Density has the invariant fast path (surface_invariants.h).
template <class Density>
constexpr bool has_invariant_density() {
  return requires { Density::invariants; };
}

/// True if Density supplies its jet derivatives in closed form:
///   double jet_derivatives(const Jet<double>& x, const PointContext& c, double wg,
///                          JetGradient* g, double wh, JetHessian* h) const;
/// (adds wg df/dj and wh d2f/dj2 where non-null, within its JetUse range; returns f).
template <class Density>
constexpr bool has_analytic_jet_derivatives() {
  return requires { Density::analytic_jet_derivatives; };
}

/// The Dual number type in which Density is evaluated for derivatives of order Order.
template <int Order, class Density>
using DensityDual =
    Dual<Order, jet_use_count(jet_use_of<Density>()), jet_use_offset(jet_use_of<Density>())>;

/// The jet of the current configuration with its components seeded as independent
/// variables (component k, coordinate c -> jet variable 3k + c; components outside D's
/// active range are constants).
template <class D>
discretisation::Jet<D> seed_jet(const discretisation::Jet<double>& j) {
  discretisation::Jet<D> d;
  const Eigen::Vector3d* src[6] = {&j.x, &j.a1, &j.a2, &j.a11, &j.a12, &j.a22};
  typename discretisation::Jet<D>::Vec3* dst[6] = {&d.x, &d.a1, &d.a2, &d.a11, &d.a12, &d.a22};
  for (int k = 0; k < 6; ++k)
    for (int c = 0; c < 3; ++c) (*dst[k])[c] = D::variable((*src[k])[c], 3 * k + c);
  return d;
}
/// All 18 components active.
template <int Order>
discretisation::Jet<Dual<Order>> seed_jet(const discretisation::Jet<double>& j) {
  return seed_jet<Dual<Order>>(j);
}

namespace detail {

/// g_i += w sum_k B(i,k) G(3 (k - K0) .. +2) over the active components k = K0 .. K0 + N/3 - 1
/// (K0 = Offset / 3): the chain rule back to the 18-slot jet layout.
template <int N, int Offset, class GradOut>
void add_gradient(const BasisBlock& B, double w, const Eigen::Matrix<double, N, 1>& G,
                  GradOut& g) {
  static_assert(N % 3 == 0 && Offset % 3 == 0, "whole jet components");
  constexpr int K0 = Offset / 3, K = N / 3;
  const Eigen::Index n = B.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Vector3d gi = B(i, K0) * G.template segment<3>(0);
    for (int k = 1; k < K; ++k) gi.noalias() += B(i, K0 + k) * G.template segment<3>(3 * k);
    g.template segment<3>(3 * i) += w * gi;
  }
}

/// H_ij += w sum_(k,l) B(i,k) B(j,l) F(3k.., 3l..) over the active components, with F the
/// (packed, mirrored once here) jet Hessian; the upper block triangle is computed and
/// mirrored, so the result is exactly symmetric.
template <int N, int Offset, class HessOut>
void add_hessian(const BasisBlock& B, double w, const Eigen::Matrix<double, N, N>& F, HessOut& h) {
  static_assert(N % 3 == 0 && Offset % 3 == 0, "whole jet components");
  constexpr int K0 = Offset / 3, K = N / 3;
  const Eigen::Index n = B.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::Matrix<double, 3, N> P = B(i, K0) * F.template topRows<3>();
    for (int k = 1; k < K; ++k) P.noalias() += B(i, K0 + k) * F.template middleRows<3>(3 * k);
    for (Eigen::Index j = i; j < n; ++j) {
      Eigen::Matrix3d Hij = B(j, K0) * P.template leftCols<3>();
      for (int l = 1; l < K; ++l) Hij.noalias() += B(j, K0 + l) * P.template middleCols<3>(3 * l);
      Hij *= w;
      if (j == i) {
        const Eigen::Matrix3d sym = 0.5 * (Hij + Hij.transpose());
        h.template block<3, 3>(3 * i, 3 * i) += sym;
      } else {
        h.template block<3, 3>(3 * i, 3 * j) += Hij;
        h.template block<3, 3>(3 * j, 3 * i) += Hij.transpose();
      }
    }
  }
}

/// The same from the packed jet Hessian of a Dual number.
template <int N, int Offset, class HessOut>
void add_hessian(const BasisBlock& B, double w, const PackedSymmetric<N>& packed, HessOut& h) {
  add_hessian<N, Offset>(B, w, packed.full(), h);
}

}  // namespace detail

/// The generic quadrature loop. Returns the element energy; g (3n) and h (3n x 3n) are
/// overwritten when non-null.
/// @param[in] f  any object with the density member template described above
template <class Density>
double integrate_pointwise(const Density& f, const ElementState& e,
                           Eigen::Ref<Eigen::VectorXd>* g, Eigen::Ref<Eigen::MatrixXd>* h) {
  [[maybe_unused]] const Eigen::Index n = e.basis.values().rows();
  MEMSHELL_ASSERT(e.x.rows() == n && e.X.rows() == n,
                  "element " << e.element << ": " << e.x.rows() << " current / " << e.X.rows()
                             << " reference control points for " << n << " basis rows");
  if (g) {
    MEMSHELL_ASSERT(g->size() == 3 * n, "gradient size " << g->size());
    g->setZero();
  }
  if (h) {
    MEMSHELL_ASSERT(h->rows() == 3 * n && h->cols() == 3 * n, "Hessian size " << h->rows());
    h->setZero();
  }
  double energy = 0.0;
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const discretisation::Jet<double> X = discretisation::make_jet<double>(e.X, B);
    const discretisation::Jet<double> x = discretisation::make_jet<double>(e.x, B);
    const PointContext c{e, q, B, X};
    const double w = e.basis.weights[q];
    if constexpr (has_analytic_jet_derivatives<Density>()) {
      if (h || g) {
        constexpr int N = DensityDual<1, Density>::active_count;
        constexpr int Off = DensityDual<1, Density>::active_offset;
        JetGradient G = JetGradient::Zero();
        JetHessian F;
        if (h) F.setZero();
        energy += w * f.jet_derivatives(x, c, 1.0, &G, 1.0, h ? &F : nullptr);
        if (g)
          detail::add_gradient<N, Off>(B, w, Eigen::Matrix<double, N, 1>(G.template segment<N>(Off)),
                                       *g);
        if (h)
          detail::add_hessian<N, Off>(
              B, w, Eigen::Matrix<double, N, N>(F.template block<N, N>(Off, Off)), *h);
        continue;
      }
    }
    if constexpr (has_invariant_density<Density>()) {
      // Fast path: Dual numbers over the invariants, analytic chain rule to the jet.
      constexpr InvariantUse U = Density::invariants;
      constexpr int Nj = invariant_jet_count(U);
      constexpr int offset = 3;  // a_1 is jet variable 3
      if (h || g) {
        const auto Jc = detail::invariant_jacobian<U>(x);
        if (h) {
          using D2 = InvariantDual<2, U>;
          const D2 d = f.invariant_density(seed_invariants<D2, U>(x), c);
          energy += w * d.v;
          if (g)
            detail::add_gradient<Nj, offset>(
                B, w, detail::invariant_gradient<U, 2>(Jc, d), *g);
          detail::add_hessian<Nj, offset>(B, w, detail::invariant_hessian<U>(x, Jc, d), *h);
        } else {
          using D1 = InvariantDual<1, U>;
          const D1 d = f.invariant_density(seed_invariants<D1, U>(x), c);
          energy += w * d.v;
          detail::add_gradient<Nj, offset>(B, w, detail::invariant_gradient<U, 1>(Jc, d), *g);
        }
        continue;
      }
    }
    if (h) {
      using D2 = DensityDual<2, Density>;
      const D2 d = f.density(seed_jet<D2>(x), c);
      energy += w * d.v;
      if (g) detail::add_gradient<D2::active_count, D2::active_offset>(B, w, d.g, *g);
      detail::add_hessian<D2::active_count, D2::active_offset>(B, w, d.h, *h);
    } else if (g) {
      using D1 = DensityDual<1, Density>;
      const D1 d = f.density(seed_jet<D1>(x), c);
      energy += w * d.v;
      detail::add_gradient<D1::active_count, D1::active_offset>(B, w, d.g, *g);
    } else {
      energy += w * f.density(x, c);
    }
  }
  return energy;
}

/// One quadrature point of a density for the fused assembly: returns f and adds wg df/dj,
/// wh d2f/dj2 into the 18-slot jet arrays (only the active block of the term).
template <class Density>
double add_point_derivatives(const Density& f, const PointContext& c,
                             const discretisation::Jet<double>& x, double wg, JetGradient* g,
                             double wh, JetHessian* h) {
  if constexpr (has_analytic_jet_derivatives<Density>()) {
    if (!g && !h) return f.density(x, c);
    return f.jet_derivatives(x, c, wg, g, wh, h);
  } else if constexpr (has_invariant_density<Density>()) {
    constexpr InvariantUse U = Density::invariants;
    constexpr int Nj = invariant_jet_count(U);
    if (!g && !h) return f.density(x, c);
    const auto Jc = detail::invariant_jacobian<U>(x);
    if (h) {
      using D2 = InvariantDual<2, U>;
      const D2 d = f.invariant_density(seed_invariants<D2, U>(x), c);
      if (g) g->template segment<Nj>(3) += wg * detail::invariant_gradient<U, 2>(Jc, d);
      h->template block<Nj, Nj>(3, 3) += wh * detail::invariant_hessian<U>(x, Jc, d);
      return d.v;
    }
    using D1 = InvariantDual<1, U>;
    const D1 d = f.invariant_density(seed_invariants<D1, U>(x), c);
    g->template segment<Nj>(3) += wg * detail::invariant_gradient<U, 1>(Jc, d);
    return d.v;
  } else {
    if (h) {
      using D2 = DensityDual<2, Density>;
      constexpr int N = D2::active_count, Off = D2::active_offset;
      const D2 d = f.density(seed_jet<D2>(x), c);
      if (g) g->template segment<N>(Off) += wg * d.g;
      const Eigen::Matrix<double, N, N> F = d.h.full();
      h->template block<N, N>(Off, Off) += wh * F;
      return d.v;
    }
    if (g) {
      using D1 = DensityDual<1, Density>;
      constexpr int N = D1::active_count, Off = D1::active_offset;
      const D1 d = f.density(seed_jet<D1>(x), c);
      g->template segment<N>(Off) += wg * d.g;
      return d.v;
    }
    return f.density(x, c);
  }
}

/// Base of the terms that are a pointwise density (CRTP): implements the Term interface
/// through integrate_pointwise. Derived supplies density<S>(jet, context).
template <class Derived>
class PointwiseTerm : public Term {
 public:
  double energy(const ElementState& e) const override {
    return integrate_pointwise(derived(), e, nullptr, nullptr);
  }
  void gradient(const ElementState& e, Eigen::Ref<Eigen::VectorXd> g) const override {
    integrate_pointwise(derived(), e, &g, nullptr);
  }
  void hessian(const ElementState& e, Eigen::Ref<Eigen::MatrixXd> h) const override {
    integrate_pointwise(derived(), e, nullptr, &h);
  }
  void evaluate(const ElementState& e, bool want_gradient, bool want_hessian, double& energy_out,
                Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<Eigen::MatrixXd> h) const override {
    energy_out = integrate_pointwise(derived(), e, want_gradient ? &g : nullptr,
                                     want_hessian ? &h : nullptr);
  }
  bool has_jet_density() const override { return true; }
  double add_jet_derivatives(const ElementState& e, int q, const discretisation::Jet<double>& x,
                             const discretisation::Jet<double>& X, double wg, JetGradient* g,
                             double wh, JetHessian* h) const override {
    const BasisBlock B = e.basis.at(q);
    const PointContext c{e, q, B, X};
    return add_point_derivatives(derived(), c, x, wg, g, wh, h);
  }

 private:
  const Derived& derived() const { return static_cast<const Derived&>(*this); }
};

}  // namespace memshell::physics

/// Explicit instantiation of a term's quadrature loop and density (in the term's .cpp);
/// its header declares MEMSHELL_DECLARE_POINTWISE_TERM(T) so that no other translation
/// unit instantiates the heavy Dual code again.
#define MEMSHELL_INSTANTIATE_POINTWISE_TERM(T)                                                 \
  template class ::memshell::physics::PointwiseTerm<T>;                                        \
  template double T::density<double>(const ::memshell::discretisation::Jet<double>&,           \
                                     const ::memshell::physics::PointContext&) const;          \
  template ::memshell::physics::DensityDual<1, T>                                              \
  T::density<::memshell::physics::DensityDual<1, T>>(                                          \
      const ::memshell::discretisation::Jet<::memshell::physics::DensityDual<1, T>>&,          \
      const ::memshell::physics::PointContext&) const;                                         \
  template ::memshell::physics::DensityDual<2, T>                                              \
  T::density<::memshell::physics::DensityDual<2, T>>(                                          \
      const ::memshell::discretisation::Jet<::memshell::physics::DensityDual<2, T>>&,          \
      const ::memshell::physics::PointContext&) const

#define MEMSHELL_DECLARE_POINTWISE_TERM(T) \
  extern template class ::memshell::physics::PointwiseTerm<T>

/// Explicit instantiation of a fast-path term's invariant density (in the term's .cpp,
/// beside MEMSHELL_INSTANTIATE_POINTWISE_TERM), for callers of integrate_pointwise outside it.
#define MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(T)                                              \
  template double T::invariant_density<double>(                                                \
      const ::memshell::physics::SurfaceInvariants<double>&,                                   \
      const ::memshell::physics::PointContext&) const;                                         \
  template ::memshell::physics::InvariantDual<1, T::invariants>                                \
  T::invariant_density<::memshell::physics::InvariantDual<1, T::invariants>>(                  \
      const ::memshell::physics::SurfaceInvariants<                                            \
          ::memshell::physics::InvariantDual<1, T::invariants>>&,                              \
      const ::memshell::physics::PointContext&) const;                                         \
  template ::memshell::physics::InvariantDual<2, T::invariants>                                \
  T::invariant_density<::memshell::physics::InvariantDual<2, T::invariants>>(                  \
      const ::memshell::physics::SurfaceInvariants<                                            \
          ::memshell::physics::InvariantDual<2, T::invariants>>&,                              \
      const ::memshell::physics::PointContext&) const
