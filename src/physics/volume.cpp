#include "memshell/physics/volume.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

template <class S>
S VolumeTerm::density(const discretisation::Jet<S>& x, const PointContext&) const {
  return x.x.dot(area_normal(x)) * (1.0 / 3.0);
}

double VolumeTerm::jet_derivatives(const discretisation::Jet<double>& x, const PointContext&,
                                double wg, JetGradient* g, double wh, JetHessian* h) const {
  return add_triple_product_derivatives(x, 1.0 / 3.0, wg, g, wh, h);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(VolumeTerm);

}  // namespace memshell::physics
