#include "memshell/physics/position_penalty.h"

#include <algorithm>
#include <cmath>

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

PositionPenaltyTerm::PositionPenaltyTerm(QuadratureField k, Domain domain,
                                         const Eigen::Vector3d& mask, bool from_reference,
                                         const Eigen::Vector3d& offset)
    : k_(std::move(k)), domain_(domain), mask_(mask), from_reference_(from_reference),
      offset_(offset) {}

template <class S>
S PositionPenaltyTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  const double dM = domain_ == Domain::boundary ? curve_speed(c.X, c.edge_direction())
                                                : area_element(c.X);
  const Eigen::Vector3d target = from_reference_ ? Eigen::Vector3d(c.X.x + offset_) : offset_;
  const double k = k_(c.element(), c.q);
  const bool al = has_multipliers();
  S sum(0.0);
  for (int i = 0; i < 3; ++i) {
    if (mask_[i] == 0.0) continue;
    const S d = x.x[i] - target[i];
    S e = (0.5 * k) * (d * d);
    if (al) e += l_(c.element(), 3 * c.q + i) * d;
    sum += mask_[i] * e;
  }
  return dM * sum;
}

void PositionPenaltyTerm::set_multipliers(QuadratureField l) {
  if (l.is_constant()) throw Error("position penalty: the multipliers must be a per-point field");
  l_ = std::move(l);
}

namespace {
// Calls f(q, x - x*, k) at every quadrature point of the element.
template <class F>
void for_each_offset(const ElementState& e, bool from_reference, const Eigen::Vector3d& offset,
                     F&& f) {
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const Eigen::Vector3d X = discretisation::make_jet<double>(e.X, B).x;
    const Eigen::Vector3d x = discretisation::make_jet<double>(e.x, B).x;
    f(q, Eigen::Vector3d(x - (from_reference ? Eigen::Vector3d(X + offset) : offset)));
  }
}
}  // namespace

double PositionPenaltyTerm::condition_error(const ElementState& e) const {
  double worst = 0.0;
  for_each_offset(e, from_reference_, offset_, [&](int, const Eigen::Vector3d& d) {
    for (int i = 0; i < 3; ++i)
      if (mask_[i] != 0.0) worst = std::max(worst, std::abs(d[i]));
  });
  return worst;
}

double PositionPenaltyTerm::update_multipliers(const ElementState& e) {
  if (!has_multipliers()) throw Error("position penalty: no multiplier field to update");
  double worst = 0.0;
  for_each_offset(e, from_reference_, offset_, [&](int q, const Eigen::Vector3d& d) {
    const double k = k_(e.element, q);
    for (int i = 0; i < 3; ++i) {
      if (mask_[i] == 0.0) continue;
      l_.at(e.element, 3 * q + i) += k * d[i];
      worst = std::max(worst, std::abs(d[i]));
    }
  });
  return worst;
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(PositionPenaltyTerm);

}  // namespace memshell::physics
