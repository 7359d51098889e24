#pragma once
// Gaussian curvature energy E = int kG K da (the paper's w term kG kappa), K = det b / det a.
// On a closed surface without topology change it is the constant 2 pi kG chi
// (Gauss-Bonnet), so it exerts no force there; on an open surface
// int K da = 2 pi chi - oint k_g ds, so it acts only through the rim (a boundary moment):
// with clamped slopes it is again constant, with free rims it matters.

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class GaussianTerm final : public PointwiseTerm<GaussianTerm> {
 public:
  /// @param[in] kG  Gaussian modulus (pN nm), usually negative (about -kB)
  explicit GaussianTerm(double kG) : kG_(kG) {}
  /// A continuation in kG (scene/continuation_parameters.h).
  void set_modulus(double kG) { kG_ = kG; }
  std::string name() const override { return "gaussian"; }
  EnergyCategory category() const override { return EnergyCategory::gaussian; }

  /// The density reads a1 .. a22 through surface_point, never x: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::derivatives;
  /// Density per unit parametric area: kG K |a_1 x a_2|.
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric and the
  /// curvature invariants.
  static constexpr InvariantUse invariants = InvariantUse::metric_and_curvature;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;

 private:
  double kG_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(GaussianTerm);

}  // namespace memshell::physics
