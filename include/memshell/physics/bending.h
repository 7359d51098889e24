#pragma once
// Helfrich bending energy (the paper's w = kB (H - H0)^2, Materials and Methods):
//   E = int kB (H - H0)^2 da  over the current surface,
// with kB = 2 kappa (kappa the classical modulus of (1/2) kappa (2H - 2H0)^2, docs/design.md) and
// H = +1/R on an outward sphere. kB and H0 are constants or per-quadrature-point fields
// over the reference surface (a spontaneous-curvature coat, a stiffer region); the scene
// evaluates the field (e.g. a tanh rim in radius or geodesic distance) at the reference
// quadrature points.

#include <string>

#include "memshell/physics/pointwise_term.h"
#include "memshell/physics/quadrature_field.h"

namespace memshell::physics {

class BendingTerm final : public PointwiseTerm<BendingTerm> {
 public:
  /// @param[in] kB  bending modulus kB = 2 kappa (pN nm), constant or per point
  /// @param[in] H0  spontaneous mean curvature (1/nm), same sign as H (H0 > 0 favours
  ///                bulging along the normal, like an outward sphere)
  BendingTerm(QuadratureField kB, QuadratureField H0 = QuadratureField(0.0));
  std::string name() const override { return "bending"; }
  EnergyCategory category() const override { return EnergyCategory::bending; }

  /// The density reads a1 .. a22 through surface_point, never x: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::derivatives;
  /// Density per unit parametric area: kB (H - H0)^2 |a_1 x a_2|.
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric and the
  /// curvature invariants.
  static constexpr InvariantUse invariants = InvariantUse::metric_and_curvature;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;

  /// For parameter ramps (e.g. a growing coat curvature).
  QuadratureField& spontaneous_curvature() { return H0_; }
  QuadratureField& modulus() { return kB_; }

 private:
  QuadratureField kB_, H0_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(BendingTerm);

}  // namespace memshell::physics
