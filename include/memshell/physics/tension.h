#pragma once
// Surface tension of a membrane tied to a lipid reservoir: E = gamma * (current area),
// i.e. the grand potential of the reservoir at tension gamma (docs/design.md, tether force
// f0 = 2 pi sqrt(kB gamma)).

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class TensionTerm final : public PointwiseTerm<TensionTerm> {
 public:
  /// @param[in] gamma  tension (pN/nm), positive pulls the membrane taut
  explicit TensionTerm(double gamma) : gamma_(gamma) {}
  std::string name() const override { return "tension"; }
  EnergyCategory category() const override { return EnergyCategory::tension; }
  /// The density reads a1, a2: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::tangents_only;
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric invariants only.
  static constexpr InvariantUse invariants = InvariantUse::metric;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;
  void set_tension(double gamma) { gamma_ = gamma; }
  double tension() const { return gamma_; }

 private:
  double gamma_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(TensionTerm);

}  // namespace memshell::physics
