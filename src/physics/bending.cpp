#include "memshell/physics/bending.h"

namespace memshell::physics {

BendingTerm::BendingTerm(QuadratureField kB, QuadratureField H0)
    : kB_(std::move(kB)), H0_(std::move(H0)) {}

template <class S>
S BendingTerm::invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const {
  // H = mean_numerator / (2 (det a)^(3/2)), da = (det a)^(1/2) (surface_invariants.h).
  using std::sqrt;
  const S det = s.det_metric();
  const S da = sqrt(det);
  const S d = s.mean_numerator() / (2.0 * (det * da)) - H0_(c.element(), c.q);
  return kB_(c.element(), c.q) * (d * d * da);
}

template <class S>
S BendingTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(BendingTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(BendingTerm);

}  // namespace memshell::physics
