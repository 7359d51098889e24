#include "memshell/physics/rim_tension.h"

#include "memshell/core/error.h"
#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

RimTensionTerm::RimTensionTerm(double gamma, const Eigen::Vector3d& e)
    : gamma_(gamma), e_(e.normalized()) {
  if (!(e.norm() > 0)) throw InputError("rim tension: the plane normal must be non-zero");
}

template <class S>
S RimTensionTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  const Vec3<S> tau = curve_tangent(x, c.edge_direction());
  return (-0.5 * gamma_) * e_.cast<S>().dot(x.x.cross(tau));
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(RimTensionTerm);

}  // namespace memshell::physics
