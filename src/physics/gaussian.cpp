#include "memshell/physics/gaussian.h"

namespace memshell::physics {

template <class S>
S GaussianTerm::invariant_density(const SurfaceInvariants<S>& s, const PointContext&) const {
  // K da = det(beta) / (det a)^(3/2) (surface_invariants.h).
  using std::sqrt;
  const S det = s.det_metric();
  return kG_ * ((s.b11 * s.b22 - s.b12 * s.b12) / (det * sqrt(det)));
}

template <class S>
S GaussianTerm::density(const discretisation::Jet<S>& x, const PointContext& c) const {
  return invariant_density(surface_invariants(x), c);
}

MEMSHELL_INSTANTIATE_POINTWISE_TERM(GaussianTerm);
MEMSHELL_INSTANTIATE_INVARIANT_DENSITY(GaussianTerm);

}  // namespace memshell::physics
