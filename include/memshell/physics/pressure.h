#pragma once
// A given pressure difference p (inside minus outside) on a closed surface: the work term
// E = -p V with V = (1/3) int x . n da. Its variation is the follower load
// -int p n . dx da, and because it derives from the potential -p V its tangent is exact and
// symmetric. Positive p inflates. Closed surfaces only (on an open surface the work depends
// on the origin; use BandPressureTerm and read its caveat).

#include <string>

#include "memshell/physics/pointwise_term.h"

namespace memshell::physics {

class PressureTerm final : public PointwiseTerm<PressureTerm> {
 public:
  /// @param[in] p  pressure difference (pN/nm^2), positive inflates
  explicit PressureTerm(double p) : p_(p) {}
  std::string name() const override { return "pressure"; }
  EnergyCategory category() const override { return EnergyCategory::load; }
  /// -p x . (a_1 x a_2) / 3.
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// The density reads x, a1, a2 (pointwise_term.h, JetUse).
  static constexpr JetUse uses = JetUse::position_and_tangents;
  /// Closed-form jet derivatives (point_geometry.h, add_triple_product_derivatives).
  static constexpr bool analytic_jet_derivatives = true;
  double jet_derivatives(const discretisation::Jet<double>& x, const PointContext& c, double wg,
                         JetGradient* g, double wh, JetHessian* h) const;
  void set_pressure(double p) { p_ = p; }
  double pressure() const { return p_; }

 private:
  double p_;
};

MEMSHELL_DECLARE_POINTWISE_TERM(PressureTerm);

}  // namespace memshell::physics
