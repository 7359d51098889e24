#pragma once
// The current area A = int da as a constraint quantity: assembly sums it over the surface
// and imposes A = A0 with one Lagrange multiplier, which it reports as the tension
// (docs/design.md). The energy of this term is the area itself (nm^2), not an energy.

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class AreaTerm final : public PointwiseTerm<AreaTerm> {
 public:
  std::string name() const override { return "area"; }
  EnergyCategory category() const override { return EnergyCategory::constraint; }
  /// The density reads a1, a2: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::tangents_only;
  /// |a_1 x a_2| (nm^2 per unit parametric area).
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric invariants only.
  static constexpr InvariantUse invariants = InvariantUse::metric;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;
};

MEMSHELL_DECLARE_POINTWISE_TERM(AreaTerm);

}  // namespace memshell::physics
