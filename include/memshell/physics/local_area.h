#pragma once
// Local area incompressibility J = 1 (J = da/dA, current over reference area element): the
// paper imposes it with a Lagrange multiplier field lambda, w = ... + lambda (J - 1).
//
// Formulation chosen: augmented Lagrangian at the quadrature points,
//   E = int [ lambda (J - 1) + (K_a / 2) (J - 1)^2 ] dA     (per reference area),
// with the multiplier field lambda (pN/nm, a tension) held fixed during a Newton solve and
// updated between solves by Uzawa's rule lambda <- lambda + K_a (J - 1)
// (update_multipliers). Why this and not a discrete multiplier field as an unknown: a
// multiplier interpolated with the same smooth basis as x violates the inf-sup (LBB)
// condition and gives the oscillating tension Sauer et al. 2017 report; multipliers at the
// quadrature points with a finite K_a give a positive-definite in-plane stiffness (no saddle
// point, so CHOLMOD's Cholesky path applies), and the Uzawa updates drive J -> 1 without
// letting K_a grow (no penalty locking). With lambda = 0 it is the plain penalty
// (1/2) K_a (J - 1)^2, a compressible membrane of area modulus K_a.
// Measured caveat (docs/solver.md "Local area incompressibility"): J = 1 at every
// quadrature point is more constraints than dofs, and the converged per-point lambda is not
// uniform on a sphere (max - min 13.2 pN/nm against the mean 0.05 = the Laplace tension):
// the forces and the mean are right, the pointwise field oscillates.

#include <string>

#include "memshell/physics/pointwise_term.h"
#include "memshell/physics/quadrature_field.h"

namespace memshell::physics {

class LocalAreaTerm final : public PointwiseTerm<LocalAreaTerm> {
 public:
  /// @param[in] Ka      penalty / area-stretch modulus (pN/nm), > 0
  /// @param[in] lambda  multiplier field (pN/nm); a per-point field to allow updates
  explicit LocalAreaTerm(double Ka, QuadratureField lambda = QuadratureField(0.0));
  std::string name() const override { return "local_area"; }
  EnergyCategory category() const override { return EnergyCategory::constraint; }
  /// The density reads a1, a2: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::tangents_only;
  /// (lambda (J - 1) + Ka/2 (J - 1)^2) |A_1 x A_2|, J = |a_1 x a_2| / |A_1 x A_2|.
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric invariants only.
  static constexpr InvariantUse invariants = InvariantUse::metric;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;

  /// Area ratio J at each quadrature point of the element.
  /// @param[out] J  quadrature_count() values, resized by the callee
  static void area_ratios(const ElementState& e, Eigen::VectorXd& J);
  /// Uzawa update lambda <- lambda + Ka (J - 1) on the element's points; returns
  /// max |J - 1| there. Needs a per-point multiplier field (throws memshell::Error otherwise).
  double update_multipliers(const ElementState& e);

  QuadratureField& multipliers() { return lambda_; }
  const QuadratureField& multipliers() const { return lambda_; }
  double modulus() const { return Ka_; }

 private:
  double Ka_;
  QuadratureField lambda_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(LocalAreaTerm);

}  // namespace memshell::physics
