#pragma once
// The membrane reservoir pulling on a sliding rim: the frame tension gamma, conjugate to the
// area A_e that the rim encloses projected on the plane perpendicular to e,
//   E = - gamma A_e,   A_e = int e . n dA = int e . (a_1 x a_2) dxi
// (Stokes: the signed projected area of any surface bounded by the rim, overhangs counted
// negative). Its variation is the paper's rim traction t = gamma n~ (Fig. 1c): drawing the
// rim in by du costs gamma du per unit length; in the interior e . (a_1 x a_2) is a null
// Lagrangian. With local area incompressibility (the membrane area held) it is the only work
// the reservoir does.
//
// Why a surface integral and not the rim's line integral (1/2) oint e . (x x dx): the two are
// equal in exact arithmetic, but the membrane area that the local area constraint holds is
// integrated with the element rule, and the excess area A - A_e must be measured with the same
// rule. With the line integral the flat disk's two areas differed by 1.6e-3 (its rim is exact
// to the 4-point Gauss rule, the area only to the degree-4 triangle rule), which on the 400 nm
// budding disk is worth 15 % of the small-H0 bud's energy. With this form the flat patch is in
// equilibrium at lambda = gamma exactly, and |a_1 x a_2| - e . (a_1 x a_2) >= 0 point by point.
// It acts on every rim of the patch: the scene allows it when the tensioned rim is the only
// one that is not held.

#include <string>

#include <Eigen/Core>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class FrameTensionTerm final : public PointwiseTerm<FrameTensionTerm> {
 public:
  /// @param[in] gamma  reservoir tension (pN/nm), > 0 pulls the rim outwards
  /// @param[in] e      normal of the projection plane (the reservoir's normal)
  FrameTensionTerm(double gamma, const Eigen::Vector3d& e);
  std::string name() const override { return "frame_tension"; }
  EnergyCategory category() const override { return EnergyCategory::load; }
  static constexpr JetUse uses = JetUse::tangents_only;
  /// -gamma e . (a_1 x a_2) (pN nm per unit parametric area).
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  void set_tension(double gamma) { gamma_ = gamma; }
  double tension() const { return gamma_; }

 private:
  double gamma_;
  Eigen::Vector3d e_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(FrameTensionTerm);

}  // namespace memshell::physics
