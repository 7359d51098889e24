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

Eigen::Vector3d PositionPenaltyTerm::edge_mean_offset(const ElementState& e,
                                                      double* mean_k) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double measure = 0.0, ksum = 0.0;
  for (int q = 0; q < e.basis.quadrature_count(); ++q) {
    const BasisBlock B = e.basis.at(q);
    const discretisation::Jet<double> X = discretisation::make_jet<double>(e.X, B);
    const Eigen::Vector3d x = discretisation::make_jet<double>(e.x, B).x;
    const PointContext c{e, q, B, X};
    const double w = e.basis.weights[q] * (domain_ == Domain::boundary
                                               ? curve_speed(X, c.edge_direction())
                                               : area_element(X));
    const Eigen::Vector3d target = from_reference_ ? Eigen::Vector3d(X.x + offset_) : offset_;
    sum += w * (x - target);
    ksum += w * k_(e.element, q);
    measure += w;
  }
  if (mean_k) *mean_k = ksum / measure;
  return mask_.cwiseAbs().cwiseSign().cwiseProduct(sum / measure);
}

double PositionPenaltyTerm::condition_error(const ElementState& e) const {
  return edge_mean_offset(e, nullptr).cwiseAbs().maxCoeff();
}

double PositionPenaltyTerm::update_multipliers(const ElementState& e) {
  if (!has_multipliers()) throw Error("position penalty: no multiplier field to update");
  double k = 0.0;
  const Eigen::Vector3d m = edge_mean_offset(e, &k);
  for (int q = 0; q < e.basis.quadrature_count(); ++q)
    for (int i = 0; i < 3; ++i)
      if (mask_[i] != 0.0) l_.at(e.element, 3 * q + i) += k * m[i];
  return m.cwiseAbs().maxCoeff();
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(PositionPenaltyTerm);

}  // namespace memshell::physics
