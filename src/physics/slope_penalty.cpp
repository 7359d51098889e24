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
Eigen::Matrix<S, 3, 1> SlopePenaltyTerm::target_normal(const discretisation::Jet<S>& x,
                                                       const PointContext& c) const {
  if (target_ == SlopeTarget::reference_normal) return unit_normal(c.X).cast<S>();
  const Vec3<S> tau = curve_tangent(x, c.edge_direction());
  const Vec3<S> m = tau.cross(e_.cast<S>());
  using std::sqrt;
  const Vec3<S> nu = m / sqrt(m.dot(m));
  const double ce = std::cos(phi_), se = std::sin(phi_);
  Vec3<S> t;
  for (int i = 0; i < 3; ++i) t[i] = ce * e_[i] - se * nu[i];
  return t;
}

template <class S>
S SlopePenaltyTerm::conormal_mismatch(const discretisation::Jet<S>& x, const PointContext& c,
                                      const Eigen::Matrix<S, 3, 1>& n,
                                      const Eigen::Matrix<S, 3, 1>& target) const {
  const Vec3<S> b = curve_tangent(x, c.edge_direction()).cross(target);
  using std::sqrt;
  return n.dot(b) / sqrt(b.dot(b));
}

template <class S>
S SlopePenaltyTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  const double dS = curve_speed(c.X, c.edge_direction());
  const Vec3<S> n = unit_normal(x);
  const Vec3<S> t = target_normal(x, c);
  const Vec3<S> d = n - t;
  S e = (0.5 * k_) * d.dot(d);
  if (has_multipliers()) e += l_(c.element(), c.q) * conormal_mismatch(x, c, n, t);
  return dS * e;
}

void SlopePenaltyTerm::set_multipliers(QuadratureField l) {
  if (l.is_constant()) throw Error("slope penalty: the multipliers must be a per-point field");
  l_ = std::move(l);
}

double SlopePenaltyTerm::edge_mismatch(const ElementState& e) const {
  double sum = 0.0, length = 0.0;
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const discretisation::Jet<double> X = discretisation::make_jet<double>(e.X, B);
    const discretisation::Jet<double> x = discretisation::make_jet<double>(e.x, B);
    const PointContext c{e, q, B, X};
    const double w = e.basis.weights[q] * curve_speed(X, c.edge_direction());
    sum += w * conormal_mismatch(x, c, Eigen::Vector3d(unit_normal(x)),
                                 Eigen::Vector3d(target_normal(x, c)));
    length += w;
  }
  return sum / length;
}

double SlopePenaltyTerm::point_mismatch(const ElementState& e) const {
  double worst = 0.0;
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const discretisation::Jet<double> X = discretisation::make_jet<double>(e.X, B);
    const discretisation::Jet<double> x = discretisation::make_jet<double>(e.x, B);
    const PointContext c{e, q, B, X};
    worst = std::max(worst, (unit_normal(x) - target_normal(x, c)).norm());
  }
  return worst;
}

double SlopePenaltyTerm::update_multipliers(const ElementState& e) {
  if (!has_multipliers()) throw Error("slope penalty: no multiplier field to update");
  const double m = edge_mismatch(e);
  for (int q = 0; q < e.basis.quadrature_count(); ++q) l_.at(e.element, q) += k_ * m;
  return std::abs(m);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(SlopePenaltyTerm);

}  // namespace memshell::physics
