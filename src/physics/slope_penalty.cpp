#include "memshell/physics/slope_penalty.h"

#include <algorithm>
#include <cmath>

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

SlopePenaltyTerm::SlopePenaltyTerm(double k, SlopeTarget target, const Eigen::Vector3d& e,
                                   double phi)
    : k_(k), target_(target), e_(e.normalized()), phi_(phi) {
  if (target == SlopeTarget::angle && !(e.norm() > 0))
    throw InputError("slope penalty: plane normal must be non-zero");
}

template <class S>
Eigen::Matrix<S, 3, 1> SlopePenaltyTerm::mismatch(const discretisation::Jet<S>& x, const PointContext& c) const {
  const Vec3<S> n = unit_normal(x);
  Vec3<S> d;
  if (target_ == SlopeTarget::reference_normal) {
    const Eigen::Vector3d N = unit_normal(c.X);
    for (int i = 0; i < 3; ++i) d[i] = n[i] - N[i];
  } else {
    const Vec3<S> tau = curve_tangent(x, c.edge_direction());
    const Vec3<S> e = e_.cast<S>();
    const Vec3<S> m = tau.cross(e);
    using std::sqrt;
    const Vec3<S> nu = m / sqrt(m.dot(m));
    const double ce = std::cos(phi_), se = std::sin(phi_);
    for (int i = 0; i < 3; ++i) d[i] = n[i] - (ce * e_[i] - se * nu[i]);
  }
  return d;
}

template <class S>
S SlopePenaltyTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  const double dS = curve_speed(c.X, c.edge_direction());
  const Vec3<S> d = mismatch(x, c);
  S e = (0.5 * k_) * d.dot(d);
  if (has_multipliers()) {
    const int b = 3 * c.q;
    for (int i = 0; i < 3; ++i) e += l_(c.element(), b + i) * d[i];
  }
  return dS * e;
}

void SlopePenaltyTerm::set_multipliers(QuadratureField l) {
  if (l.is_constant()) throw Error("slope penalty: the multipliers must be a per-point field");
  l_ = std::move(l);
}

namespace {
// Calls f(q, n - n*) at every quadrature point of the element.
template <class F>
void for_each_mismatch(const SlopePenaltyTerm& t, const ElementState& e, F&& f) {
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const discretisation::Jet<double> X = discretisation::make_jet<double>(e.X, B);
    const discretisation::Jet<double> x = discretisation::make_jet<double>(e.x, B);
    f(q, Eigen::Vector3d(t.mismatch(x, PointContext{e, q, B, X})));
  }
}
}  // namespace

double SlopePenaltyTerm::condition_error(const ElementState& e) const {
  double worst = 0.0;
  for_each_mismatch(*this, e, [&](int, const Eigen::Vector3d& d) { worst = std::max(worst, d.norm()); });
  return worst;
}

double SlopePenaltyTerm::update_multipliers(const ElementState& e) {
  if (!has_multipliers()) throw Error("slope penalty: no multiplier field to update");
  double worst = 0.0;
  for_each_mismatch(*this, e, [&](int q, const Eigen::Vector3d& d) {
    for (int i = 0; i < 3; ++i) l_.at(e.element, 3 * q + i) += k_ * d[i];
    worst = std::max(worst, d.norm());
  });
  return worst;
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(SlopePenaltyTerm);

}  // namespace memshell::physics
