#include "memshell/physics/local_area.h"

#include <cmath>

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

LocalAreaTerm::LocalAreaTerm(double Ka, QuadratureField lambda)
    : Ka_(Ka), lambda_(std::move(lambda)) {
  if (!(Ka > 0)) throw InputError("local area modulus K_a must be positive");
}

template <class S>
S LocalAreaTerm::invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const {
  using std::sqrt;
  const double dA = area_element(c.X);
  const S Jm1 = sqrt(s.det_metric()) * (1.0 / dA) - 1.0;
  return (lambda_(c.element(), c.q) + 0.5 * Ka_ * Jm1) * Jm1 * dA;
}

template <class S>
S LocalAreaTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

void LocalAreaTerm::area_ratios(const ElementState& e, Eigen::VectorXd& J) {
  const int nq = e.basis.quadrature_count();
  J.resize(nq);
  for (int q = 0; q < nq; ++q) {
    const auto B = e.basis.at(q);
    J[q] = area_element(discretisation::make_jet<double>(e.x, B)) /
           area_element(discretisation::make_jet<double>(e.X, B));
  }
}

double LocalAreaTerm::update_multipliers(const ElementState& e) {
  Eigen::VectorXd J;
  area_ratios(e, J);
  double worst = 0.0;
  for (int q = 0; q < J.size(); ++q) {
    lambda_.at(e.element, q) += Ka_ * (J[q] - 1.0);
    worst = std::max(worst, std::abs(J[q] - 1.0));
  }
  return worst;
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(LocalAreaTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(LocalAreaTerm);

}  // namespace memshell::physics
