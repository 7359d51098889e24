#pragma once
// Displacement condition on the limit surface by penalty, per component:
//   E = int (k / 2) sum_c m_c (x_c - x*_c)^2 dM,
// with x* = X + u (reference position plus a prescribed displacement u, the default
// u = 0 pins the rim) or x* = u (a fixed point), m a 0/1 (or weight) mask selecting the
// components, and dM the REFERENCE measure: dS = |A_a t^a| dt on a rim (Domain::boundary),
// dA on a surface region (Domain::surface, e.g. a pulled patch under displacement control).
// Reference measure so the term is quadratic in x (constant Hessian) and its stiffness does
// not change as the rim stretches. k may be a field (zero outside the rim or region).
//
// Augmented Lagrangian (optional, set_multipliers): with a multiplier vector l per
// quadrature point (pN/nm on a rim: the reaction force per unit reference length, with
// the sign of a restoring force's negative),
//   E = int [ sum_c m_c l_c (x_c - x*_c) + (k / 2) sum_c m_c (x_c - x*_c)^2 ] dM,
// l fixed during a Newton solve and updated between solves by Uzawa's rule
// l_c <- l_c + k <x_c - x*_c> on the masked components, <.> the mean over the element
// (update_multipliers; l stays constant on each element): the position is then met in the
// mean over every rim edge with a moderate k. Per element and not per quadrature point
// because three points per rim edge and three components are more conditions than the
// limit surface has dofs there (about one control point per edge); see slope_penalty.h.
// l = 0 is the plain penalty.

#include <string>

#include "memshell/physics/pointwise_term.h"
#include "memshell/physics/quadrature_field.h"

namespace memshell::physics {

class PositionPenaltyTerm final : public PointwiseTerm<PositionPenaltyTerm> {
 public:
  /// @param[in] k              penalty stiffness (pN/nm^2 on a rim, pN/nm^3 on a surface)
  /// @param[in] mask           per-component weights (1 = constrained, 0 = free)
  /// @param[in] from_reference x* = X + offset if true, x* = offset if false
  /// @param[in] offset         prescribed displacement or fixed point (nm)
  PositionPenaltyTerm(QuadratureField k, Domain domain,
                      const Eigen::Vector3d& mask = Eigen::Vector3d::Ones(),
                      bool from_reference = true,
                      const Eigen::Vector3d& offset = Eigen::Vector3d::Zero());
  std::string name() const override { return "position_penalty"; }
  EnergyCategory category() const override { return EnergyCategory::boundary; }
  Domain domain() const override { return domain_; }
  template <class S>
  S density(const discretisation::Jet<S>& x, const PointContext& c) const;
  /// Displacement control: ramp the prescribed displacement (or fixed point).
  void set_offset(const Eigen::Vector3d& u) { offset_ = u; }

  /// Augmented Lagrangian: the multiplier field, three values per quadrature point
  /// (element e of the term's domain, index 3 q + c for component c, pN/nm on a rim).
  /// Throws memshell::Error if it is not a per-point field.
  void set_multipliers(QuadratureField l);
  bool has_multipliers() const { return !l_.is_constant(); }
  QuadratureField& multipliers() { return l_; }
  const QuadratureField& multipliers() const { return l_; }
  /// max over the masked components of |<x_c - x*_c>|, the element mean (nm).
  double condition_error(const ElementState& e) const;
  /// Uzawa update l_c <- l_c + <k> <x_c - x*_c> (masked components, same value at every
  /// point of the element; needs multipliers); returns the condition error before (nm).
  double update_multipliers(const ElementState& e);

 private:
  /// Element mean of the masked offset x - x* (nm) and, if mean_k, of k.
  Eigen::Vector3d edge_mean_offset(const ElementState& e, double* mean_k) const;

  QuadratureField k_;
  Domain domain_;
  Eigen::Vector3d mask_;
  bool from_reference_;
  Eigen::Vector3d offset_;
  QuadratureField l_{0.0};
};

MEMSHELL_DECLARE_POINTWISE_TERM(PositionPenaltyTerm);

}  // namespace memshell::physics
