#include "memshell/physics/frame_tension.h"

#include "memshell/core/error.h"
#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

FrameTensionTerm::FrameTensionTerm(double gamma, const Eigen::Vector3d& e)
    : gamma_(gamma), e_(e.normalized()) {
  if (!(e.norm() > 0)) throw InputError("frame tension: the plane normal must be non-zero");
}

template <class S>
S FrameTensionTerm::density(const discretisation::Jet<S>& x, const PointContext&) const {
  return (-gamma_) * e_.cast<S>().dot(area_normal(x));
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(FrameTensionTerm);

}  // namespace memshell::physics
