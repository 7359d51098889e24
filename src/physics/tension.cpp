#include "memshell/physics/tension.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

template <class S>
S TensionTerm::invariant_density(const SurfaceInvariants<S>& s, const PointContext&) const {
  using std::sqrt;
  return gamma_ * sqrt(s.det_metric());
}

template <class S>
S TensionTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(TensionTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(TensionTerm);

}  // namespace memshell::physics
