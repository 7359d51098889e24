#pragma once
// The membrane reservoir acting on a rim: a traction of magnitude gamma along the rim's
// in-plane outward normal, per CURRENT length (the paper's "surface tension gamma applied on
// the membrane boundary", t = gamma n~). It is the variation of
//   E = - gamma A_e,   A_e = (1/2) oint e . (x x dx/dt) dt,
// the area that the rim encloses projected on the plane perpendicular to e (a frame
// tension): dE = -gamma oint (dx x e) . ... = -gamma oint du . nu ds with nu = tau x e, the
// in-plane conormal, so drawing the rim in by du costs gamma du per unit length. Unlike a
// dead traction (traction.h) it follows the rim, and unlike gamma * (membrane area) it is
// not blind when the membrane area is held (local area incompressibility): there the only
// work the reservoir can do is through the rim.
//
// Orientation: boundary edges run with the surface to their left, so for a disk with its
// normal along +e the outer rim is counter-clockwise about e and A_e > 0; an inner rim
// (annulus) runs the other way and subtracts its hole. The sum over one closed loop is
// translation invariant (oint dx = 0, exact in the quadrature: x is a cubic on the edge).

#include <string>

#include <Eigen/Core>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class RimTensionTerm final : public PointwiseTerm<RimTensionTerm> {
 public:
  /// @param[in] gamma  reservoir tension (pN/nm), > 0 pulls the rim outwards
  /// @param[in] e      unit normal of the projection plane (the reservoir's normal)
  RimTensionTerm(double gamma, const Eigen::Vector3d& e);
  std::string name() const override { return "rim_tension"; }
  EnergyCategory category() const override { return EnergyCategory::load; }
  Domain domain() const override { return Domain::boundary; }
  static constexpr JetUse uses = JetUse::position_and_tangents;
  /// -gamma e . (x x x_t) / 2 (pN nm per unit edge parameter).
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  void set_tension(double gamma) { gamma_ = gamma; }
  double tension() const { return gamma_; }

 private:
  double gamma_;
  Eigen::Vector3d e_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(RimTensionTerm);

}  // namespace memshell::physics
