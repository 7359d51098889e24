#include "memshell/physics/area.h"

#include "memshell/physics/point_geometry.h"

namespace memshell::physics {

template <class S>
S AreaTerm::invariant_density(const SurfaceInvariants<S>& s, const PointContext&) const {
  using std::sqrt;
  return sqrt(s.det_metric());
}

template <class S>
S AreaTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(AreaTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(AreaTerm);

}  // namespace memshell::physics
