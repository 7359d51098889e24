#include "memshell/physics/pressure.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

template <class S>
S PressureTerm::density(const discretisation::Jet<S>& x, const PointContext&) const {
  return x.x.dot(area_normal(x)) * (-p_ / 3.0);
}

double PressureTerm::jet_derivatives(const discretisation::Jet<double>& x, const PointContext&,
                                double wg, JetGradient* g, double wh, JetHessian* h) const {
  return add_triple_product_derivatives(x, -p_ / 3.0, wg, g, wh, h);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(PressureTerm);

}  // namespace memshell::physics
