#pragma once
// The enclosed volume V = (1/3) int x . n da (divergence theorem, div x = 3) of a closed,
// outward-oriented surface, as a constraint quantity: assembly imposes V = V0 with one
// Lagrange multiplier, reported as the pressure. The value of this term is a volume (nm^3).
// On an open surface the integral depends on the origin and is not a volume.

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class VolumeTerm final : public PointwiseTerm<VolumeTerm> {
 public:
  std::string name() const override { return "volume"; }
  EnergyCategory category() const override { return EnergyCategory::constraint; }
  /// The density reads x, a1, a2: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::position_and_tangents;
  /// x . (a_1 x a_2) / 3 (nm^3 per unit parametric area).
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Closed-form jet derivatives (point_geometry.h, add_triple_product_derivatives).
  static constexpr bool analytic_jet_derivatives = true;
  double jet_derivatives(const discretisation::Jet<double>& x, const PointContext& c, double wg,
                         JetGradient* g, double wh, JetHessian* h) const;
};

MEMSHELL_DECLARE_POINTWISE_TERM(VolumeTerm);

}  // namespace memshell::physics
