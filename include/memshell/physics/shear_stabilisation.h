#pragma once
// Stabilisation of the in-plane zero-energy modes of a liquid membrane (the Helfrich energy
// has no shear stiffness, so tangential control-point motion is free; Sauer, Duong,
// Mandadapu & Steigmann 2017, J Comput Phys, "A stabilized finite element formulation for
// liquid shells"; the source paper adds it "of smaller magnitude relative to the bending
// terms"). Energy, per reference area,
//   E = int (mu / 2) (I1 / J - 2) dA,   I1 = A^ab a_ab,  J = sqrt(det a / det A),
// the shear-only part of a neo-Hookean membrane: with principal stretches l1, l2,
// I1 / J - 2 = (l1 - l2)^2 / (l1 l2) >= 0, zero exactly for rigid motions and pure
// dilations, so it neither resists area change nor bending. The reference metric A_ab is
// either
//  - StabilisationMetric::reference: the ElementState's X (Sauer et al.'s 'A-st'), which
//    biases the final shape by O(mu) where the shape is sheared against the reference, or
//  - StabilisationMetric::previous_step: a configuration the solver sets with
//    set_previous_configuration after each converged load step ('a-st'); the bias then
//    vanishes as the steps converge (the energy acts like an in-plane viscosity). Until the
//    first call the ElementState's X is used (the natural first step). Nothing in density()
//    throws, so the term is safe inside parallel element loops.

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

enum class StabilisationMetric { reference, previous_step };

class ShearStabilisationTerm final : public PointwiseTerm<ShearStabilisationTerm> {
 public:
  /// @param[in] mu  stabilisation shear modulus (pN/nm), small against kB / L^2
  ShearStabilisationTerm(double mu, StabilisationMetric metric = StabilisationMetric::reference);
  std::string name() const override { return "shear_stabilisation"; }
  EnergyCategory category() const override { return EnergyCategory::stabilisation; }
  /// The density reads a1, a2; the reference metric is data: its Dual numbers carry derivatives
  /// with respect to these jet components only (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::tangents_only;
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Fast path (surface_invariants.h): the density is a function of the metric invariants only.
  static constexpr InvariantUse invariants = InvariantUse::metric;
  template <class S>
  S invariant_density(const SurfaceInvariants<S>& s, const PointContext& c) const;

  /// previous_step metric: the configuration of all control points (rows indexed by
  /// ControlId::index()), e.g. the last converged state (nm). Copied.
  void set_previous_configuration(const Eigen::Ref<const Eigen::MatrixX3d>& points);
  void set_modulus(double mu) { mu_ = mu; }
  double modulus() const { return mu_; }

 private:
  double mu_;
  StabilisationMetric metric_;
  Eigen::MatrixX3d previous_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(ShearStabilisationTerm);

}  // namespace memshell::physics
